#include "ssm/common/health.hpp"

#include <gtest/gtest.h>

#include "common/health_test_util.hpp"
#include "ssm/common/process.hpp"

namespace ssm::common {
namespace {

using Sink = test::HealthSink;
using test::metric;

TEST(Health, PublishesCountersRatesAndGaugesAtItsRate) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  Sink sink;
  lcm.subscribe("HEALTH", &Sink::on, &sink);
  HealthReporter health(lcm, "scanner_driver", "left", 2.0);
  const core::TimeUs t0 = 1'000'000;
  health.count("scans", 10);
  health.set("clock_offset_s", 0.25);
  EXPECT_TRUE(health.maybe_publish(t0));
  health.count("scans", 25);
  EXPECT_FALSE(health.maybe_publish(t0 + 400'000));  // 2 Hz: not yet
  health.set_level(ssm::health_t::LEVEL_WARN, "no scans for 0.5 s");
  EXPECT_TRUE(health.maybe_publish(t0 + 500'000));
  while (lcm.handleTimeout(0) > 0) {}
  ASSERT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(sink.got[1].process, "scanner_driver");
  EXPECT_EQ(sink.got[1].instance, "left");
  EXPECT_EQ(sink.got[1].level, ssm::health_t::LEVEL_WARN);
  EXPECT_EQ(metric(sink.got[1], "scans"), 35.0);
  EXPECT_DOUBLE_EQ(metric(sink.got[1], "scans_rate_hz"), 50.0);  // 25 in 0.5 s
  EXPECT_EQ(metric(sink.got[1], "clock_offset_s"), 0.25);
}

TEST(Process, LcmUrlFlagWinsOverEnvironment) {
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=0", 1);
  EXPECT_EQ(resolve_lcm_url("memq://"), "memq://");
  EXPECT_EQ(resolve_lcm_url(""), "udpm://239.255.76.67:7667?ttl=0");
  unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(resolve_lcm_url(""), "");
}

}  // namespace
}  // namespace ssm::common
