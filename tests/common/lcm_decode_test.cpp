#include "ssm/common/lcm_decode.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "ssm/laser_scan_t.hpp"

namespace ssm::common {
namespace {

// A laser_scan_t whose nranges reads -1. Offset by hand from the .lcm field
// order: fingerprint 8, utime 8, device_utime 8, scanner_id "left" (int32
// length 5 + "left\0") 9, seq 4, five doubles 40 -> nranges at byte 77.
std::vector<std::uint8_t> scan_with_negative_length() {
  ssm::laser_scan_t m{};
  m.scanner_id = "left";
  m.sender = "scanner_left";
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  EXPECT_EQ(bytes[77] | bytes[78] | bytes[79] | bytes[80], 0);  // nranges = 0 where we think it is
  bytes[77] = bytes[78] = bytes[79] = bytes[80] = 0xFF;          // -1, big-endian
  return bytes;
}

TEST(DecodeLcm, AWellFormedMessageDecodes) {
  ssm::laser_scan_t m{};
  m.scanner_id = "right";
  m.ranges_m = {1.5F, 2.5F};
  m.nranges = 2;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  ssm::laser_scan_t out;
  ASSERT_TRUE(decode_lcm(out, bytes.data(), bytes.size()));
  EXPECT_EQ(out.scanner_id, "right");
  EXPECT_EQ(out.ranges_m, (std::vector<float>{1.5F, 2.5F}));
}

TEST(DecodeLcm, ANegativeArrayLengthIsRefusedNotThrown) {
  const auto bytes = scan_with_negative_length();
  ssm::laser_scan_t raw;
  // lcm-gen's own decode throws on it: the reason decode_lcm exists.
  EXPECT_ANY_THROW(raw.decode(bytes.data(), 0, static_cast<int>(bytes.size())));
  ssm::laser_scan_t m;
  EXPECT_FALSE(decode_lcm(m, bytes.data(), bytes.size()));
}

TEST(DecodeLcm, TruncatedAndForeignBytesAreRefused) {
  const auto bytes = scan_with_negative_length();
  ssm::laser_scan_t m;
  EXPECT_FALSE(decode_lcm(m, bytes.data(), 40));
  const char junk[] = "not a laser scan";
  EXPECT_FALSE(decode_lcm(m, junk, sizeof junk));
}

}  // namespace
}  // namespace ssm::common
