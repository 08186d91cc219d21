#pragma once
// Decoding laser_scan_t for offline re-tracking, faster than lcm-gen's
// decode(): the same result (every field, the authentication trailer
// included, the type hash checked, -1 on any malformed or truncated message)
// but the two float arrays are byte-swapped in one vectorisable loop instead
// of byte by byte. Measured in BM_RetrackRealLog (52 s log, 2600 scans with
// intensities): 2-5 ms of decoding against 6-14 ms with lcm-gen's, about 4.5
// ms of CPU, a tenth of a ~45 ms run (tools/ssm_retrack/README.md).
// Unlike lcm-gen's decode it returns -1 (rather than throwing) for a
// negative array length or an empty string length.
#include <cstddef>
#include <cstdint>

#include "ssm/laser_scan_t.hpp"

namespace ssm::tools {

// Bytes consumed, or -1 when `data` is not a valid laser_scan_t.
int decode_scan(const uint8_t* data, std::size_t size, ssm::laser_scan_t& out);

}  // namespace ssm::tools
