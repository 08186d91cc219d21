#include "ssm/core/safety/monitor_failsafe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safety/monitor_test_util.hpp"

namespace ssm::core {

using testing::Harness;
using testing::kT0;
using testing::person;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Runs the harness into RUN, applies `spoil`, and expects STOP with `needle` in the reason.
template <class F>
void expect_stop(F spoil, const std::string& needle, OcclusionPolicy policy = OcclusionPolicy::kIgnore) {
  Harness h;
  h.cfg.occlusion_policy = policy;
  h.tracks.tracks = {person(1, 5.0)};
  h.step(kT0);
  h.step(kT0 + 1'000'000);
  ASSERT_EQ(h.out.command.op, CommandOp::kResume) << h.out.reason;
  const TimeUs at = h.now + 50'000;
  h.tracks.utime = h.robot.utime = h.occlusion.utime = at;
  spoil(h, at);
  const auto& d = h.step(at, false);
  EXPECT_EQ(d.command.op, CommandOp::kStop) << needle;
  EXPECT_TRUE(d.failsafe);
  EXPECT_NE(d.reason.find(needle), std::string::npos) << d.reason;
}
}  // namespace

TEST(MonitorFailsafe, ARogueOrSkewedChannelStopsWithItsReasonFirst) {
  // Fresh, healthy, clear inputs: only the channel fault stops, and it is named
  // before anything else (here also a tracker fault).
  expect_stop([](Harness& h, TimeUs) { h.channel_faults = {"stop: rogue input on TRACKS: 3 rejected"}; },
              "rogue input on TRACKS");
  expect_stop(
      [](Harness& h, TimeUs) {
        h.channel_faults = {"stop: clock skew: sender 'tracker' on TRACKS is 0.300 s ahead", "stop: rogue input on X"};
        h.tracks.status = TrackerStatus::kFault;
      },
      "clock skew: sender 'tracker'");
}
TEST(MonitorFailsafe, StaleTracks) {
  expect_stop([](Harness& h, TimeUs at) { h.tracks.utime = at - 310'000; }, "tracks stale");
}
TEST(MonitorFailsafe, StaleRobotCircles) {
  expect_stop([](Harness& h, TimeUs at) { h.robot.utime = at - 210'000; }, "robot circles stale");
}
TEST(MonitorFailsafe, StaleOcclusionWhenThePolicyNeedsIt) {
  expect_stop([](Harness& h, TimeUs at) { h.occlusion.utime = at - 510'000; }, "occlusion map stale",
              OcclusionPolicy::kSlow);
}
TEST(MonitorFailsafe, TrackerFault) {
  expect_stop([](Harness& h, TimeUs) {
    h.tracks.status = TrackerStatus::kFault;
    h.tracks.status_text = "scanner left silent";
  }, "tracker fault: scanner left silent");
}
TEST(MonitorFailsafe, NaNInTrack) {
  expect_stop([](Harness& h, TimeUs) { h.tracks.tracks[0].velocity.vx_m_s = kNaN; }, "non-finite value in track 1");
}
TEST(MonitorFailsafe, InfInTrackCovariance) {
  expect_stop([](Harness& h, TimeUs) { h.tracks.tracks[0].covariance(2, 2) = kInf; }, "non-finite value in track 1");
}
TEST(MonitorFailsafe, NaNInRobot) {
  expect_stop([](Harness& h, TimeUs) { h.robot.circles[0].position.x_m = kNaN; }, "non-finite value in robot circle 'tool'");
  expect_stop([](Harness& h, TimeUs) { h.robot.commanded_speed_m_s = kInf; }, "non-finite commanded speed");
}
TEST(MonitorFailsafe, NaNInOcclusion) {
  expect_stop([](Harness& h, TimeUs) {
    h.occlusion.regions = {{false, {{1, 1}, {2, 1}, {kNaN, 2}}}};
  }, "non-finite vertex in occluded region 0", OcclusionPolicy::kSlow);
}
TEST(MonitorFailsafe, TracksFromTheFuture) {
  expect_stop([](Harness& h, TimeUs at) { h.tracks.utime = at + 60'000; }, "tracks from the future");
}
TEST(MonitorFailsafe, RobotFromTheFuture) {
  expect_stop([](Harness& h, TimeUs at) { h.robot.utime = at + 60'000; }, "robot circles from the future");
}
TEST(MonitorFailsafe, ContradictoryValues) {
  expect_stop([](Harness& h, TimeUs) { h.tracks.tracks[0].radius_m = -0.1; }, "negative radius");
  expect_stop([](Harness& h, TimeUs) { h.tracks.tracks[0].covariance(0, 0) = -0.01; }, "negative variance");
  expect_stop([](Harness& h, TimeUs) { h.tracks.tracks[0].covariance(0, 1) = 0.5; }, "not symmetric");
  expect_stop([](Harness& h, TimeUs) { h.robot.circles.clear(); }, "no robot circles");
  expect_stop([](Harness& h, TimeUs) { h.robot.commanded_speed_m_s = -0.1; }, "negative commanded speed");
  expect_stop([](Harness& h, TimeUs) { h.robot.circles[0].radius_m = -1; }, "negative radius");
  expect_stop([](Harness& h, TimeUs) { h.occlusion.regions = {{false, {{1, 1}, {2, 1}}}}; },
              "2 vertices", OcclusionPolicy::kStop);
}
TEST(MonitorFailsafe, InvalidConfig) {
  expect_stop([](Harness& h, TimeUs) { h.cfg.a_m_s2 = 0.0; }, "invalid config: a_m_s2");
  expect_stop([](Harness& h, TimeUs) { h.cfg.t_r_s = kNaN; }, "invalid config: t_r_s");
}
TEST(MonitorFailsafe, SkewWithinToleranceIsAccepted) {
  Harness h;
  h.tracks.utime = h.robot.utime = kT0 + 40'000;  // 40 ms ahead, tolerance 50 ms
  MonitorInputs in{&h.tracks, &h.robot, &h.occlusion};
  EXPECT_FALSE(failsafe_reason(h.cfg, in, kT0));
}
TEST(MonitorFailsafe, RecoversAfterTheFaultClears) {
  Harness h;
  h.tracks.tracks = {person(1, 5.0)};
  h.tracks.status = TrackerStatus::kFault;
  EXPECT_EQ(h.step(kT0).command.op, CommandOp::kStop);
  h.tracks.status = TrackerStatus::kOk;
  EXPECT_EQ(h.step(kT0 + 100'000).command.op, CommandOp::kStop);  // hold starts
  EXPECT_EQ(h.step(kT0 + 1'100'000).command.op, CommandOp::kResume);
}
TEST(MonitorFailsafe, InputAges) {
  Harness h;
  h.tracks.utime = kT0 - 100'000;
  h.robot.utime = kT0 - 20'000;
  const auto a = input_ages({&h.tracks, &h.robot, nullptr}, kT0);
  EXPECT_NEAR(a.tracks_s, 0.1, 1e-12);
  EXPECT_NEAR(a.robot_s, 0.02, 1e-12);
  EXPECT_EQ(a.occlusion_s, -1.0);
}

}  // namespace ssm::core
