#pragma once
// Decoding laser_scan_t for offline re-tracking, faster than lcm-gen's
// decode(): the same result (every field, the type hash checked, -1 on any
// malformed or truncated message) but the two float arrays are byte-swapped
// in one vectorisable loop instead of element by element. Re-tracking
// decodes every scan of a log; this is most of its decode time.
// Unlike lcm-gen's decode it also returns -1 (rather than throwing) for a
// negative array length or an empty string length.
#include <cstddef>
#include <cstdint>

#include "ssm/laser_scan_t.hpp"

namespace ssm::tools {

// Bytes consumed, or -1 when `data` is not a valid laser_scan_t.
int decode_scan(const uint8_t* data, std::size_t size, ssm::laser_scan_t& out);

}  // namespace ssm::tools
