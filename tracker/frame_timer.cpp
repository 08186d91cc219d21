#include "frame_timer.hpp"

#include "ssm/common/cpu_clock.hpp"

namespace ssm::tracker {

FrameTimer::FrameTimer(bool enabled) : enabled_(enabled), start_us_(enabled ? common::thread_cpu_us() : 0) {}

std::int64_t FrameTimer::elapsed_us() const { return enabled_ ? common::thread_cpu_us() - start_us_ : 0; }

}  // namespace ssm::tracker
