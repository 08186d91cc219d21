#pragma once
// Time is always an argument in core/: microseconds since the Unix epoch (or
// since a device's start-up where the name says so), as in every LCM message.
#include <cstdint>

namespace ssm::core::inline base {

using TimeUs = std::int64_t;     // a point in time, us
using DurationUs = std::int64_t; // a span of time, us

constexpr double us_to_s(DurationUs us) { return static_cast<double>(us) * 1e-6; }
constexpr DurationUs s_to_us(double s) { return static_cast<DurationUs>(s * 1e6 + (s >= 0 ? 0.5 : -0.5)); }

}  // namespace ssm::core::base
