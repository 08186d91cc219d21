// Approach events on hand-made trials whose answers follow from the construction:
// the human closes at 0.5 m/s from 4 m to 1 m (t = 6 s) and walks back; the TCP
// runs at 1 m/s, reacts to a STOP in 0.1 s and brakes at 5 m/s^2 (0.2 s, 0.1 m).
#include "ssm/core/evaluation/approach_events.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ssm::core {
namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr double kC = 1.15;

TimeUs at(double t_s) { return kT0 + s_to_us(t_s); }

// Speed and position of a TCP at 1 m/s along x that gets a STOP at stop_s.
struct Braking {
  double stop_s;
  double speed(double t) const {
    const double tb = stop_s + 0.1;
    if (t < tb) return 1.0;
    return std::max(0.0, 1.0 - 5.0 * (t - tb));
  }
  double x(double t) const {
    const double tb = stop_s + 0.1;
    if (t < tb) return t;
    const double u = std::min(t - tb, 0.2);
    return tb + u - 2.5 * u * u;
  }
};

// 100 Hz for 10 s; sample i at t = i / 100.
std::vector<TruthSample> make_truth(const Braking& b) {
  std::vector<TruthSample> v;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.01;
    TruthSample s;
    s.utime = at(t);
    s.tcp = {b.x(t), 0.0};
    s.tcp_speed_m_s = b.speed(t);
    s.contact_threshold_m = kC;
    s.distance_m = i <= 600 ? 4.0 - 0.005 * i : 1.0 + 0.005 * (i - 600);
    v.push_back(s);
  }
  return v;
}

// RESUME heartbeats at 20 Hz, STOP from stop_s to resume_s.
std::vector<CommandSample> make_commands(double stop_s, double resume_s) {
  std::vector<CommandSample> v;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 0.05;
    const bool stop = t >= stop_s - 1e-9 && t < resume_s - 1e-9;
    v.push_back({at(t), stop ? CommandOp::stop : CommandOp::resume});
  }
  return v;
}

const std::vector<ThresholdSample> kThresholds = {{at(0.0), 3.0}, {at(4.5), 2.5}};

TEST(ApproachEvents, StopInTimePasses) {
  EventParams p;
  p.approach_threshold_m = 1.995;  // d < 1.995 from sample 402 on
  const auto events = find_approach_events(make_truth({5.0}), kThresholds,
                                           make_commands(5.0, 8.5), p);
  ASSERT_EQ(events.size(), 1u);
  const ApproachEvent& e = events[0];
  EXPECT_EQ(e.start_us, at(4.02));
  // Ends at the first sample above 1.995 + 0.05: 1 + 0.005 (i - 600) > 2.045 -> i = 810.
  EXPECT_EQ(e.end_us, at(8.09));
  EXPECT_FALSE(e.open_at_end);
  EXPECT_NEAR(e.min_distance_m, 1.0, 1e-9);
  EXPECT_EQ(e.min_distance_us, at(6.0));
  EXPECT_DOUBLE_EQ(e.contact_threshold_m, kC);
  ASSERT_TRUE(e.stop_issued_us);
  EXPECT_EQ(*e.stop_issued_us, at(5.0));
  ASSERT_TRUE(e.pause_threshold_m);
  EXPECT_DOUBLE_EQ(*e.pause_threshold_m, 2.5);  // S in force when the stop was issued
  ASSERT_TRUE(e.stopping_time_s);
  EXPECT_NEAR(*e.stopping_time_s, 0.30, 1e-9);  // 0.1 s reaction + 1/5 s braking
  EXPECT_NEAR(*e.stopping_distance_m, 0.20, 1e-9);  // 0.1 m + v^2 / 2a = 0.1 m
  // d < 1.15 first at sample 571 (1.145), robot at rest since 5.30 s.
  ASSERT_TRUE(e.contact_threshold_crossed_us);
  EXPECT_EQ(*e.contact_threshold_crossed_us, at(5.71));
  EXPECT_DOUBLE_EQ(*e.speed_at_contact_threshold_m_s, 0.0);
  EXPECT_NEAR(e.time_below_contact_s, 0.59, 1e-9);  // samples 571..629
  EXPECT_TRUE(e.stopped_before_contact);
}

TEST(ApproachEvents, LateStopFails) {
  EventParams p;
  p.approach_threshold_m = 1.995;
  // STOP at 5.6 s: braking from 5.7 s; at 5.71 s the TCP still runs at 0.95 m/s.
  const auto events = find_approach_events(make_truth({5.6}), kThresholds,
                                           make_commands(5.6, 8.5), p);
  ASSERT_EQ(events.size(), 1u);
  const ApproachEvent& e = events[0];
  EXPECT_FALSE(e.stopped_before_contact);
  EXPECT_NEAR(*e.speed_at_contact_threshold_m_s, 0.95, 1e-9);
  EXPECT_NEAR(e.max_speed_below_contact_m_s, 0.95, 1e-9);
  EXPECT_EQ(*e.stop_issued_us, at(5.6));
  EXPECT_NEAR(*e.stopping_time_s, 0.30, 1e-9);
}

TEST(ApproachEvents, PauseThresholdDrivesTheEventWhenNoDistanceIsGiven) {
  const std::vector<ThresholdSample> s = {{at(0.0), 2.5}};
  const auto events = find_approach_events(make_truth({5.0}), s, make_commands(5.0, 8.5), {});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].start_us, at(3.01));   // 4 - 0.005 i < 2.5 from i = 301
  EXPECT_EQ(events[0].end_us, at(9.10));     // first above 2.55 at i = 911
  EXPECT_DOUBLE_EQ(events[0].approach_threshold_m, 2.5);
}

TEST(ApproachEvents, FallbackDistanceWithoutMonitorStatus) {
  EventParams p;
  p.fallback_approach_m = 3.5;  // d < 3.5 from i = 101
  const auto events = find_approach_events(make_truth({100.0}), {}, {}, p);  // never brakes
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].start_us, at(1.01));
  EXPECT_TRUE(events[0].open_at_end);  // d = 3.0 at 10 s, below 3.55
  EXPECT_FALSE(events[0].stop_issued_us);
  EXPECT_FALSE(events[0].stopping_time_s);
  EXPECT_FALSE(events[0].pause_threshold_m);
  // No STOP, so the robot runs at 1 m/s through the contact threshold.
  EXPECT_FALSE(events[0].stopped_before_contact);
}

TEST(ApproachEvents, ThresholdNeverBelowContactThreshold) {
  EventParams p;
  p.approach_threshold_m = 0.5;  // below C: the event must still cover every crossing of C
  const auto events = find_approach_events(make_truth({5.0}), kThresholds,
                                           make_commands(5.0, 8.5), p);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].start_us, at(5.71));
  EXPECT_DOUBLE_EQ(events[0].approach_threshold_m, kC);
}

TEST(ApproachEvents, StopAlreadyInForceCountsFromItsOnset) {
  EventParams p;
  p.approach_threshold_m = 1.995;
  const auto events = find_approach_events(make_truth({3.0}), kThresholds,
                                           make_commands(3.0, 8.5), p);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(*events[0].stop_issued_us, at(3.0));
  EXPECT_DOUBLE_EQ(*events[0].pause_threshold_m, 3.0);
  EXPECT_NEAR(*events[0].stopping_time_s, 0.30, 1e-9);
}

TEST(ApproachEvents, TwoDipsAreTwoEventsAndNoHumanIsNoEvent) {
  std::vector<TruthSample> truth;
  for (int i = 0; i < 300; ++i) {
    TruthSample s;
    s.utime = at(i * 0.01);
    s.contact_threshold_m = kC;
    s.tcp_speed_m_s = 0.0;
    if (i < 50) s.distance_m = 3.0;
    else if (i < 100) s.distance_m = 1.5;
    else if (i < 150) s.distance_m = std::nullopt;  // human left the cell
    else if (i < 200) s.distance_m = 1.2;
    else s.distance_m = 3.0;
    truth.push_back(s);
  }
  EventParams p;
  p.approach_threshold_m = 2.0;
  const auto events = find_approach_events(truth, {}, {}, p);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].start_us, at(0.50));
  EXPECT_EQ(events[0].end_us, at(0.99));
  EXPECT_EQ(events[1].start_us, at(1.50));
  EXPECT_EQ(events[1].end_us, at(1.99));
  EXPECT_DOUBLE_EQ(events[1].min_distance_m, 1.2);
  EXPECT_TRUE(events[0].stopped_before_contact);  // at rest all along
  EXPECT_FALSE(events[0].contact_threshold_crossed_us);
}

TEST(ApproachEvents, CommandHelpers) {
  const std::vector<CommandSample> c = {{at(0), CommandOp::stop},   {at(1), CommandOp::resume},
                                        {at(2), CommandOp::slow},   {at(3), CommandOp::stop},
                                        {at(4), CommandOp::stop},   {at(5), CommandOp::resume}};
  EXPECT_EQ(stop_onset_at(c, at(0.5)), at(0));
  EXPECT_FALSE(stop_onset_at(c, at(1.5)));
  EXPECT_EQ(stop_onset_at(c, at(4.5)), at(3));
  EXPECT_FALSE(stop_onset_at(c, at(-1)));
  EXPECT_EQ(first_stop_onset_in(c, at(0.5), at(10)), at(3));
  EXPECT_FALSE(first_stop_onset_in(c, at(3.5), at(10)));  // 4 s repeats the STOP, no onset
  EXPECT_EQ(pause_threshold_at(kThresholds, at(4.4)), 3.0);
  EXPECT_EQ(pause_threshold_at(kThresholds, at(4.5)), 2.5);
  EXPECT_FALSE(pause_threshold_at(kThresholds, at(-0.1)));
}

}  // namespace
}  // namespace ssm::core
