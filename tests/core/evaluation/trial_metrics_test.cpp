#include "ssm/core/evaluation/trial_metrics.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;

TruthSample sample(double t_s, double x, double v, std::optional<double> d = std::nullopt) {
  TruthSample s;
  s.utime = kT0 + s_to_us(t_s);
  s.tcp = {x, 0.0};
  s.tcp_speed_m_s = v;
  s.distance_m = d;
  s.contact_threshold_m = 1.15;
  return s;
}

// Out 1 m and back at 1 m/s (100 Hz), then 1 s at rest: 2 m travelled.
std::vector<TruthSample> shuttle() {
  std::vector<TruthSample> v;
  for (int i = 0; i <= 100; ++i) v.push_back(sample(i * 0.01, i * 0.01, 1.0, 3.0));
  for (int i = 1; i <= 100; ++i) v.push_back(sample(1.0 + i * 0.01, 1.0 - i * 0.01, 1.0, 2.0));
  for (int i = 1; i <= 100; ++i) v.push_back(sample(2.0 + i * 0.01, 0.0, 0.0, 2.5));
  return v;
}

TEST(TrialMetrics, TravelIsThePathLength) {
  EXPECT_NEAR(robot_travel_m(shuttle()), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(robot_travel_m({}), 0.0);
}

TEST(TrialMetrics, TimeAtFullSpeedAndAtRest) {
  const auto t = shuttle();
  // Samples 0..200 (t = 0..2 s) run at 1 m/s and each stands for 0.01 s.
  EXPECT_NEAR(time_at_full_speed_s(t, 1.0), 2.01, 1e-9);
  EXPECT_NEAR(time_at_rest_s(t, 0.01), 1.0 - 0.01, 1e-9);  // the last sample stands for nothing
  EXPECT_DOUBLE_EQ(time_at_full_speed_s(t, 2.0), 0.0);    // never near 2 m/s
  EXPECT_DOUBLE_EQ(observed_full_speed_m_s(t), 1.0);
}

TEST(TrialMetrics, GapsInTheLogAreNotCounted) {
  const std::vector<TruthSample> t = {sample(0.0, 0.0, 1.0), sample(5.0, 5.0, 1.0),
                                      sample(5.01, 5.01, 1.0)};
  EXPECT_NEAR(time_at_full_speed_s(t, 1.0, 0.05, 0.1), 0.1 + 0.01, 1e-9);
}

TEST(TrialMetrics, Summary) {
  const auto truth = shuttle();
  ApproachEvent pass, fail;
  fail.stopped_before_contact = false;
  const std::vector<CommandSample> cmds = {{kT0, CommandOp::stop}, {kT0 + 1, CommandOp::stop},
                                           {kT0 + 2, CommandOp::resume}, {kT0 + 3, CommandOp::stop}};
  auto t2 = truth;
  t2[10].contact = t2[11].contact = true;
  const TrialSummary s = summarize_trial(t2, cmds, {pass, fail, pass}, std::nullopt);
  EXPECT_EQ(s.events, 3);
  EXPECT_EQ(s.failures, 1);
  EXPECT_NEAR(s.robot_travel_m, 2.0, 1e-9);
  EXPECT_NEAR(s.time_at_full_speed_s, 2.01, 1e-9);
  EXPECT_DOUBLE_EQ(s.full_speed_m_s, 1.0);
  EXPECT_NEAR(s.duration_s, 3.0, 1e-9);
  ASSERT_TRUE(s.min_distance_m);
  EXPECT_DOUBLE_EQ(*s.min_distance_m, 2.0);
  EXPECT_EQ(s.contacts, 1);
  EXPECT_EQ(s.stops_issued, 2);
  // A stated full speed overrides the observed one.
  EXPECT_DOUBLE_EQ(summarize_trial(truth, {}, {}, 2.0).time_at_full_speed_s, 0.0);
}

}  // namespace
}  // namespace ssm::core
