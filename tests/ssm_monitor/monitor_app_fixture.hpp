#pragma once
// The ssm_monitor app over memq:// with a ManualClock, shared by
// monitor_app_test.cpp (decisions, outputs) and monitor_auth_test.cpp
// (signed commands, rogue and replayed inputs, clock skew). Expected values by
// hand from the worked example (static, K_H 2.0, K_R 0.5, T_R 0.41, A 5,
// C 0.9 -> S 2.15 m):
//   RESUME needs D >= 2.15 + hysteresis 0.2 = 2.35 m for the hold time (1 s);
//   SLOW 0.25: S = 2 (0.41 + 0.05) + 0.1025 + 0.00625 + 0.9 = 1.92875 m;
//   SLOW 0.1:  S = 2 (0.41 + 0.02) + 0.041 + 0.001 + 0.9 = 1.802 m;
//   even K_R = 0 needs K_H T_R + C = 1.72 m.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <string>
#include <vector>

#include "../core/safety/monitor_test_util.hpp"
#include "common/auth_test_util.hpp"
#include "monitor_messages.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/health_t.hpp"
#include "ssm/ssm_command_t.hpp"
#include "ssm/ssm_status_t.hpp"
#include "ssm_monitor/monitor_app.hpp"

// A named namespace: both test files use the one fixture type.
namespace ssm::monitor::apptest {

using core::CommandOp;
using core::TimeUs;

using ssm::test::test_key;

// The core tests' worked-example configuration, so both test the same numbers.
inline MonitorSettings test_settings() {
  MonitorSettings s;
  s.decision = core::testing::worked_example_config();
  s.key = test_key();
  s.sender = "ssm_monitor";
  common::InputAuth a;
  a.keys = {test_key()};
  a.max_age_us = 2'000'000;
  a.max_future_us = 200'000;
  a.max_clock_skew_us = 50'000;
  a.sender = "tracker";
  s.tracks_auth = s.occlusion_auth = a;
  a.sender = "robot_bridge";
  s.robot_auth = a;
  return s;
}

struct Received {
  std::vector<ssm::ssm_command_t> commands;
  std::vector<ssm::ssm_status_t> statuses;
  std::vector<ssm::health_t> health;
  void on_command(const lcm::ReceiveBuffer*, const std::string&, const ssm::ssm_command_t* m) {
    commands.push_back(*m);
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const ssm::ssm_status_t* m) {
    statuses.push_back(*m);
  }
  void on_health(const lcm::ReceiveBuffer*, const std::string&, const ssm::health_t* m) { health.push_back(*m); }
};

class MonitorAppTest : public ::testing::Test {
 protected:
  lcm::LCM lcm{"memq://"};
  common::ManualClock clock;
  Received rx;
  // The cell's real publishers, signing with the cell key.
  common::MessageSigner tracker{"tracker", test_key(), 1000};
  common::MessageSigner bridge{"robot_bridge", test_key(), 1000};

  void SetUp() override {
    ASSERT_TRUE(lcm.good());
    lcm.subscribe("SSM_COMMAND", &Received::on_command, &rx);
    lcm.subscribe("SSM_STATUS", &Received::on_status, &rx);
    lcm.subscribe("HEALTH", &Received::on_health, &rx);
  }
  TimeUs now() const { return clock.now_utime(); }
  void drain(MonitorApp& app) {
    app.spin_once(0);
    while (lcm.handleTimeout(0) > 0) {}
  }
  void publish_robot(TimeUs utime, double speed_m_s = 0.5) {
    ssm::robot_circles_t m = test::still_tool(utime, speed_m_s);
    bridge.publish(lcm, "ROBOT_CIRCLES", m, now());
  }
  // One track at (x, 0) (none when x < 0), radius 0.2, no covariance.
  void publish_tracks(TimeUs utime, double x_m, int8_t status = ssm::track_list_t::STATUS_OK,
                      const std::string& channel = "TRACKS") {
    ssm::track_list_t m{};
    m.utime = utime;
    m.tracker_name = "test";
    m.status = status;
    m.status_text = status == ssm::track_list_t::STATUS_FAULT ? "scanner left silent" : "";
    if (x_m >= 0) m.tracks.push_back(test::confirmed_person(7, x_m, 0.2));
    m.ntracks = static_cast<int32_t>(m.tracks.size());
    m.nscans = 0;
    tracker.publish(lcm, channel, m, now());
  }
  // Fresh inputs at the clock's time, then one spin.
  void step(MonitorApp& app, double x_m, TimeUs advance_us = 0) {
    clock.advance_us(advance_us);
    publish_tracks(now(), x_m);  // tracks first: their decision sees a 40 ms old robot sample
    publish_robot(now());
    drain(app);
  }
  // Runs with fresh inputs every 40 ms for `seconds`.
  void run_for(MonitorApp& app, double x_m, double seconds) {
    for (TimeUs t = 0; t < core::s_to_us(seconds); t += 40'000) step(app, x_m, 40'000);
  }
  const ssm::ssm_command_t& last_command() const { return rx.commands.back(); }
  // Brings the monitor to RUN: a clear cell for longer than the hold time.
  void reach_run(MonitorApp& app) {
    step(app, -1);
    run_for(app, -1, 1.1);
    ASSERT_EQ(last_command().op, ssm::ssm_command_t::OP_RESUME) << last_command().reason;
  }
};

// LCM's encoding is deterministic: re-encoding what was received gives the bytes that were signed.
template <typename Msg>
bool verifies(const Msg& m, const core::AuthKey& key) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  const core::AuthKey keys[] = {key};
  return common::check_bytes(bytes.data(), bytes.size(), keys) == core::TagCheck::kValid;
}

}  // namespace ssm::monitor::apptest
