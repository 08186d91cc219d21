#include "ssm/core/safety/monitor_decision.hpp"

#include <gtest/gtest.h>

#include "safety/monitor_test_util.hpp"

namespace ssm::core {

using testing::Harness;
using testing::kT0;
using testing::person;

TEST(MonitorDecision, StopsAtStartUpUntilEveryInputArrived) {
  const auto cfg = testing::worked_example_config();
  Decision d;
  MonitorState s;
  s = decide(cfg, {}, kT0, s, d);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_TRUE(d.failsafe);
  EXPECT_NE(d.reason.find("no tracks"), std::string::npos) << d.reason;
  TracksInput t;
  t.utime = kT0;
  s = decide(cfg, {&t, nullptr, nullptr}, kT0, s, d);
  EXPECT_NE(d.reason.find("no robot circles"), std::string::npos) << d.reason;
  auto occ_cfg = cfg;
  occ_cfg.occlusion_policy = OcclusionPolicy::kSlow;
  const RobotInput r = testing::robot_at_origin(kT0);
  s = decide(occ_cfg, {&t, &r, nullptr}, kT0, s, d);
  EXPECT_NE(d.reason.find("no occlusion map"), std::string::npos) << d.reason;
  EXPECT_EQ(d.command.op, CommandOp::kStop);
}

TEST(MonitorDecision, ResumesOnlyAfterTheHoldTime) {
  Harness h;
  h.tracks.tracks = {person(1, 5.0)};
  auto d = h.step(kT0);
  EXPECT_EQ(d.target.op, CommandOp::kResume);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_TRUE(d.holding);
  EXPECT_NEAR(d.hold_remaining_s, 1.0, 1e-9);
  d = h.step(kT0 + 500'000);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_NEAR(d.hold_remaining_s, 0.5, 1e-9);
  d = h.step(kT0 + 1'000'000);
  EXPECT_EQ(d.command.op, CommandOp::kResume);
  ASSERT_EQ(d.pairs.size(), 1u);
  EXPECT_NEAR(d.pairs[0].terms.separation_m, 2.15, 1e-9);  // worked example at 0.5 m/s
  EXPECT_NEAR(d.pairs[0].margin_m, 5.0 - 2.15, 1e-9);
  EXPECT_EQ(d.object_id, 1);
  EXPECT_EQ(d.robot_circle, "tool");
}

TEST(MonitorDecision, AnInterruptionRestartsTheHold) {
  Harness h;
  h.tracks.tracks = {person(1, 5.0)};
  h.step(kT0);
  h.tracks.tracks = {person(1, 1.0)};
  EXPECT_EQ(h.step(kT0 + 600'000).target.op, CommandOp::kStop);
  h.tracks.tracks = {person(1, 5.0)};
  EXPECT_EQ(h.step(kT0 + 700'000).command.op, CommandOp::kStop);
  EXPECT_EQ(h.step(kT0 + 1'600'000).command.op, CommandOp::kStop);  // only 0.9 s clear
  EXPECT_EQ(h.step(kT0 + 1'700'000).command.op, CommandOp::kResume);
}

// STOP -> (2.3 m: SLOW 0.25 wanted) -> (5 m: RESUME wanted) inside one hold:
// the release goes to the lowest target seen (SLOW 0.25), says so, and RESUME
// then waits for its own hold.
TEST(MonitorDecision, ReleaseAfterTheHoldGoesToTheLowestTargetAndSaysSo) {
  Harness h;
  h.tracks.tracks = {person(1, 1.0)};
  EXPECT_EQ(h.step(kT0).command.op, CommandOp::kStop);
  h.tracks.tracks = {person(1, 2.3)};  // 2.3 - S(0.25) 1.929 >= 0.2, 2.3 - S(0.5) 2.15 < 0.2
  auto d = h.step(kT0 + 100'000);
  EXPECT_EQ(d.target.op, CommandOp::kSlow);
  EXPECT_TRUE(d.holding);
  h.tracks.tracks = {person(1, 5.0)};
  d = h.step(kT0 + 600'000);
  EXPECT_EQ(d.target.op, CommandOp::kResume);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  d = h.step(kT0 + 1'100'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.25);
  EXPECT_FALSE(d.holding);
  EXPECT_EQ(d.reason.rfind("slow 0.250 m/s after the hold", 0), 0u) << d.reason;
  EXPECT_NE(d.reason.find("now: resume"), std::string::npos) << d.reason;
  d = h.step(kT0 + 1'200'000);
  EXPECT_TRUE(d.holding);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_EQ(h.step(kT0 + 2'200'000).command.op, CommandOp::kResume);
}

// S at the caps (static, K_H 2): S(0.5) = 2.15, S(0.25) = 1.92875, S(0.1) = 1.802.
TEST(MonitorDecision, SlowBandCapsThenStops) {
  Harness h;
  h.run_clear();
  ASSERT_EQ(h.out.command.op, CommandOp::kResume);
  h.tracks.tracks = {person(7, 2.2)};  // 2.2 >= 2.15: stays running (no hysteresis when not releasing)
  EXPECT_EQ(h.step(h.now + 50'000).command.op, CommandOp::kResume);
  h.tracks.tracks = {person(7, 2.0)};
  auto d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.25);
  EXPECT_EQ(d.object_id, 7);
  h.tracks.tracks = {person(7, 1.85)};
  d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.1);
  h.tracks.tracks = {person(7, 1.75)};
  d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_NE(d.reason.find("object 7 / tool"), std::string::npos) << d.reason;
}

TEST(MonitorDecision, ReleaseNeedsHysteresisAtTheResumeSpeed) {
  Harness h;
  h.tracks.tracks = {person(3, 2.0)};
  // From STOP: 0.25 would leave 2.0 - 1.929 = 0.071 < 0.2, 0.1 leaves 0.198 < 0.2.
  EXPECT_EQ(h.step(kT0).target.op, CommandOp::kStop);
  h.tracks.tracks = {person(3, 2.05)};  // 0.1 leaves 0.248 >= 0.2
  auto d = h.step(kT0 + 100'000);
  EXPECT_EQ(d.target.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.target.limit_m_s, 0.1);
  d = h.step(kT0 + 1'100'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.1);
  // Resume to the programmed speed needs D - 2.15 >= 0.2.
  h.tracks.tracks = {person(3, 2.3)};
  d = h.step(kT0 + 1'200'000);
  EXPECT_EQ(d.target.op, CommandOp::kSlow);  // 0.25 release: 2.3 - 1.929 >= 0.2
  EXPECT_DOUBLE_EQ(d.target.limit_m_s, 0.25);
  h.tracks.tracks = {person(3, 2.4)};
  d = h.step(kT0 + 2'200'000);
  // The pending release keeps the most restrictive target seen while holding.
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.25);
  d = h.step(kT0 + 3'200'000);  // the release to RESUME starts its own hold now
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_TRUE(d.holding);
  d = h.step(kT0 + 4'200'000);
  EXPECT_EQ(d.command.op, CommandOp::kResume);
}

TEST(MonitorDecision, ContinuousCapIsTheClosedFormRoot) {
  Harness h;
  h.cfg.slow_caps_m_s.clear();
  h.run_clear();
  h.tracks.tracks = {person(2, 2.0)};
  const auto d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_NEAR(d.command.limit_m_s, -4.05 + std::sqrt(4.05 * 4.05 + 2.8), 1e-8);  // 0.33207
  EXPECT_LE(d.command.limit_m_s, d.pairs[0].max_speed_m_s);
}

TEST(MonitorDecision, MostRestrictivePairWins) {
  Harness h;
  h.run_clear();
  h.robot.circles.push_back({"elbow", {1.0, 0.0}, {0.0, 0.0}, 0.1});
  h.tracks.tracks = {person(1, 6.0), person(2, -3.0), person(3, 3.0)};
  // Person 3 is 2.0 m from the elbow: slow 0.25; the rest are clear.
  const auto d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_EQ(d.pairs.size(), 6u);
  EXPECT_EQ(d.object_id, 3);
  EXPECT_EQ(d.robot_circle, "elbow");
  EXPECT_NEAR(d.min_margin_m, 2.0 - 2.15, 1e-9);
}

TEST(MonitorDecision, DynamicModeResumesAtTheProgrammedSpeedNotZero) {
  Harness h;
  h.cfg.mode = SeparationMode::kDynamic;
  // Standing human (K_H = 0), stopped robot. At zero speed S would be 0.9 m;
  // resuming to 0.5 m/s it is 0.205 + 0.025 + 0.9 = 1.13 m (+0.2 hysteresis).
  h.tracks.tracks = {person(1, 1.2)};
  auto d = h.step(kT0);
  EXPECT_NEAR(d.pairs[0].terms.separation_m, 1.13, 1e-9);
  EXPECT_EQ(d.target.op, CommandOp::kSlow);  // 0.25: 0.1025 + 0.00625 + 0.9 = 1.00875, margin 0.19 < 0.2
  EXPECT_DOUBLE_EQ(d.target.limit_m_s, 0.1);
  h.tracks.tracks = {person(1, 1.35)};
  d = h.step(kT0 + 100'000);
  EXPECT_EQ(d.target.op, CommandOp::kResume);
}

namespace {
// RUN reached, then one person 5 m away and the tracker DEGRADED (right silent).
Harness running_then_degraded() {
  Harness h;
  h.run_clear();
  h.tracks.status = TrackerStatus::kDegraded;
  h.tracks.status_text = "right silent";
  h.tracks.tracks = {person(1, 5.0)};
  return h;
}
}  // namespace

TEST(MonitorDecision, DegradedTrackerAddsMarginAndCaps) {
  Harness h = running_then_degraded();
  EXPECT_FALSE(h.state.tracker_was_degraded);
  // Losing a scanner stops at once, whatever the margins ...
  auto d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_EQ(d.reason, "stop: tracker degraded (right silent), release after the hold");
  EXPECT_TRUE(h.state.tracker_was_degraded);
  EXPECT_EQ(h.state.release.in_force.op, CommandOp::kStop);
  EXPECT_FALSE(h.state.release.pending);
  // ... and the degraded release (SLOW at the cap) waits for the hold time (1 s)
  // from the first decision that wants it.
  d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_TRUE(d.holding);
  EXPECT_EQ(d.target.op, CommandOp::kSlow);
  EXPECT_TRUE(h.state.release.pending);
  EXPECT_EQ(h.state.release.pending_since_us, h.now);
  d = h.step(h.now + 950'000);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.25);
  EXPECT_EQ(h.state.release.in_force, d.command);
  EXPECT_TRUE(h.state.tracker_was_degraded);
  EXPECT_NEAR(d.pairs[0].terms.separation_m, 2.15 + 0.3, 1e-9);
  EXPECT_NE(d.reason.find("degraded"), std::string::npos);
  h.cfg.degraded_max_speed_m_s = 0.0;
  EXPECT_EQ(h.step(h.now + 50'000).command.op, CommandOp::kStop);
}

// The stop on losing a scanner is once per loss: after the tracker recovered,
// losing one again stops again.
TEST(MonitorDecision, DegradedAgainAfterRecoveryStopsAgain) {
  Harness h = running_then_degraded();
  EXPECT_EQ(h.step(h.now + 50'000).reason, "stop: tracker degraded (right silent), release after the hold");
  h.tracks.status = TrackerStatus::kOk;
  auto d = h.step(h.now + 50'000);
  EXPECT_FALSE(h.state.tracker_was_degraded);
  EXPECT_EQ(d.target.op, CommandOp::kResume);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_TRUE(d.holding);
  h.tracks.status = TrackerStatus::kDegraded;
  d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_FALSE(d.holding);
  EXPECT_EQ(d.reason, "stop: tracker degraded (right silent), release after the hold");
  EXPECT_TRUE(h.state.tracker_was_degraded);
}

// A fail-safe stop also records that the tracker was DEGRADED: the next
// decision with good inputs goes straight to the held degraded release.
TEST(MonitorDecision, FailsafeStopRemembersTheDegradedTracker) {
  Harness h = running_then_degraded();
  const auto circles = h.robot.circles;
  h.robot.circles.clear();
  auto d = h.step(h.now + 50'000);
  EXPECT_TRUE(d.failsafe);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
  EXPECT_TRUE(h.state.tracker_was_degraded);
  h.robot.circles = circles;
  d = h.step(h.now + 50'000);
  EXPECT_FALSE(d.failsafe);
  EXPECT_EQ(d.target.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.target.limit_m_s, 0.25);
  EXPECT_TRUE(d.holding);
  EXPECT_EQ(d.command.op, CommandOp::kStop);
}

TEST(MonitorDecision, OcclusionPolicies) {
  // A hidden square 2.0..2.5 m from the tool: an unseen person at 2.0 m.
  OccludedRegion r;
  r.polygon = {{2.0, -0.5}, {2.5, -0.5}, {2.5, 0.5}, {2.0, 0.5}};
  for (auto [policy, op] : {std::pair{OcclusionPolicy::kIgnore, CommandOp::kResume},
                            std::pair{OcclusionPolicy::kSlow, CommandOp::kSlow},
                            std::pair{OcclusionPolicy::kStop, CommandOp::kStop}}) {
    Harness h;
    h.cfg.occlusion_policy = policy;
    h.run_clear();
    h.occlusion.regions = {r};
    const auto d = h.step(h.now + 50'000);
    EXPECT_EQ(d.command.op, op) << to_string(policy) << ": " << d.reason;
    if (policy != OcclusionPolicy::kIgnore) {
      ASSERT_EQ(d.pairs.size(), 1u);
      EXPECT_TRUE(d.pairs[0].occluded);
      EXPECT_EQ(d.object_id, -1);
      EXPECT_NEAR(d.pairs[0].distance_m, 2.0, 1e-12);
      EXPECT_NEAR(d.pairs[0].terms.separation_m, 2.15, 1e-9);  // K_H static, C_H + C_R
    }
  }
}

TEST(MonitorDecision, OcclusionIgnoresSmallRegionsAndRegionsOutsideTheProtectedArea) {
  Harness h;
  h.cfg.occlusion_policy = OcclusionPolicy::kStop;
  h.cfg.protected_area = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
  h.run_clear();
  OccludedRegion tiny, outside;
  tiny.polygon = {{1.0, 0.0}, {1.1, 0.0}, {1.1, 0.1}, {1.0, 0.1}};  // 0.01 m^2 < 0.05
  outside.polygon = {{4.0, 0.0}, {5.0, 0.0}, {5.0, 1.0}, {4.0, 1.0}};
  h.occlusion.regions = {tiny, outside};
  EXPECT_EQ(h.step(h.now + 50'000).command.op, CommandOp::kResume);
  EXPECT_TRUE(h.out.pairs.empty());
}

TEST(MonitorDecision, DangerIndexAsSlowCap) {
  Harness h;
  auto& di = h.cfg.danger;
  di.enabled = true;
  di.use_as_slow_cap = true;
  di.params.weight_distance = 0.0;
  di.params.weight_force = 1.0;
  di.params.weight_accel = 0.0;
  di.params.stop_time_s = 0.5;
  di.params.critical_force_n = 660.0;  // mass-spring, M 40, m 5, K 250 kN/m: 0.2214 m/s
  di.params.critical_accel_m_s2 = critical_accel_from_hic(250.0, 0.025);
  di.params.impact = {40.0, 5.0, 250e3, 0.025};
  h.run_clear();
  h.tracks.tracks = {person(1, 5.0)};
  const auto d = h.step(h.now + 50'000);
  EXPECT_EQ(d.command.op, CommandOp::kSlow);
  EXPECT_DOUBLE_EQ(d.command.limit_m_s, 0.1);  // the largest listed cap below 0.2214
  ASSERT_TRUE(d.pairs[0].has_danger);
  EXPECT_NEAR(d.pairs[0].danger.max_speed_force_m_s, 0.2214, 1e-4);
  EXPECT_NEAR(d.pairs[0].danger.force, 0.5 / 0.22137, 1e-3);  // at K_R = 0.5
  EXPECT_NE(d.reason.find("danger index"), std::string::npos) << d.reason;
}

TEST(MonitorDecision, StopWhenNoCapAndSlowDisabled) {
  Harness h;
  h.cfg.slow_enabled = false;
  h.run_clear();
  h.tracks.tracks = {person(1, 2.0)};
  EXPECT_EQ(h.step(h.now + 50'000).command.op, CommandOp::kStop);
}

}  // namespace ssm::core
