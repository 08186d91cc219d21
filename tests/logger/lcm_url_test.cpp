#include "ssm/logger/lcm_url.hpp"

#include <gtest/gtest.h>

namespace ssm::logger {
namespace {

TEST(LcmUrl, AddsReceiveBufferToUdpmOnly) {
  EXPECT_EQ(with_recv_buf_size("udpm://239.255.76.67:7667?ttl=0", 4096),
            "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4096");
  EXPECT_EQ(with_recv_buf_size("udpm://239.255.76.67:7667", 10), "udpm://239.255.76.67:7667?recv_buf_size=10");
  EXPECT_EQ(with_recv_buf_size("", 10), "udpm://239.255.76.67:7667?recv_buf_size=10");
  EXPECT_EQ(with_recv_buf_size("udpm://1.2.3.4:5?recv_buf_size=99", 10), "udpm://1.2.3.4:5?recv_buf_size=99");
  EXPECT_EQ(with_recv_buf_size("memq://", 10), "memq://");
  EXPECT_EQ(with_recv_buf_size("udpm://x:1", 0), "udpm://x:1");
}

}  // namespace
}  // namespace ssm::logger
