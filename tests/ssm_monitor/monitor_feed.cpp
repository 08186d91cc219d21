// monitor_feed: drives a running ssm_monitor over real LCM for the integration
// test (tests/integration/test_monitor_process.sh) and checks its commands.
//
// Publishes for --seconds: ROBOT_CIRCLES at 100 Hz (one stationary "tool"
// circle at the origin, radius 0.1, programmed 0.5 m/s), TRACKS and an empty
// OCCLUSION map at 25 Hz: one person at (x, 0) walking in at 1 m/s from 5 m to
// 1 m (t 2.5..6.5 s), standing 1 s, walking back to 5 m (t 7.5..11.5 s), staying.
// Verifies every SSM_COMMAND with the key, and prints one line per change of
// op with the person's distance. Exit 0 when: every command is signed and
// verifies, seq increases, the first command is STOP, RESUME comes before the
// approach, STOP comes while D is still above --contact-m, RESUME comes again
// after the retreat, and no gap between the utimes (publish times) of
// consecutive commands exceeds --max-gap-ms, and at least --min-rate-hz
// commands per second arrived on average. With --expect-stop TEXT instead:
// every command after the first second is STOP with TEXT in its reason.
// Its inputs are signed as the cell's tracker and bridge would sign them, with
// this process's clock (run it under libfaketime to model a skewed host).
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/key_file.hpp"
#include "ssm/occlusion_map_t.hpp"
#include "ssm/robot_circles_t.hpp"
#include "ssm/ssm_command_t.hpp"
#include "ssm/track_list_t.hpp"
#include "monitor_messages.hpp"

namespace {

using Clock = std::chrono::system_clock;
std::int64_t now_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
}

double person_x(double t) {
  if (t < 2.5) return 5.0;
  if (t < 6.5) return 5.0 - (t - 2.5);
  if (t < 7.5) return 1.0;
  if (t < 11.5) return 1.0 + (t - 7.5);
  return 5.0;
}

struct Checker {
  ssm::core::AuthKey key{};
  std::int64_t start_us = 0;
  std::int64_t last_seq = -1;
  std::int64_t last_arrival_us = 0;
  double max_gap_ms = 0.0;
  int long_gaps = 0;
  std::int64_t last_utime = 0;
  int count = 0, bad_tags = 0, bad_seq = 0;
  int last_op = -1;
  bool first_is_stop = false, resume_before_approach = false, stop_in_time = false, resume_after = false;
  double stop_distance_m = -1;
  double contact_m = 1.15;
  std::string expect_stop;        // --expect-stop: every command after 1 s must be STOP naming this
  int expected_stops = 0, unexpected = 0;

  void on_command(const lcm::ReceiveBuffer*, const std::string&, const ssm::ssm_command_t* m) {
    const std::int64_t arrival = now_utime();
    const double t = (arrival - start_us) * 1e-6;
    // Re-encoding what was received gives the signed bytes (LCM's encoding is deterministic).
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m->getEncodedSize()));
    m->encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    const ssm::core::AuthKey keys[] = {key};
    if (ssm::common::check_bytes(bytes.data(), bytes.size(), keys) != ssm::core::TagCheck::kValid ||
        m->sender != "ssm_monitor")
      ++bad_tags;
    if (m->sender_seq <= last_seq) ++bad_seq;
    last_seq = m->sender_seq;
    if (count > 0) {
      const double gap_ms = (arrival - last_arrival_us) * 1e-3;
      if (gap_ms > 75.0) {
        ++long_gaps;
        std::printf("t %6.3f s  gap %.1f ms between commands (utime gap %.1f ms)\n", t, gap_ms,
                    (m->utime - last_utime) * 1e-3);
      }
      // The monitor's own regularity: its publish times (utime). Arrival gaps
      // also include this feeder's scheduling on a loaded machine.
      max_gap_ms = std::max(max_gap_ms, (m->utime - last_utime) * 1e-3);
    }
    last_utime = m->utime;
    last_arrival_us = arrival;
    if (count == 0) first_is_stop = m->op == ssm::ssm_command_t::OP_STOP;
    if (!expect_stop.empty() && t > 1.0) {
      if (m->op == ssm::ssm_command_t::OP_STOP && m->reason.find(expect_stop) != std::string::npos) {
        ++expected_stops;
      } else if (unexpected++ == 0) {
        std::printf("t %6.3f s  unexpected command: op %d, %s\n", t, m->op, m->reason.c_str());
      }
    }
    ++count;
    if (m->op != last_op) {
      const double d = person_x(t);
      std::printf("t %6.3f s  D %.2f m  %s %.2f  %s\n", t, d,
                  m->op == 0 ? "RESUME" : m->op == 1 ? "SLOW" : "STOP", m->speed_limit_m_s, m->reason.c_str());
      if (m->op == ssm::ssm_command_t::OP_RESUME && t < 2.5) resume_before_approach = true;
      if (m->op == ssm::ssm_command_t::OP_STOP && t > 2.5 && t < 6.5 && stop_distance_m < 0) {
        stop_distance_m = d;
        stop_in_time = d > contact_m;
      }
      if (m->op == ssm::ssm_command_t::OP_RESUME && t > 7.5) resume_after = true;
      last_op = m->op;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"monitor_feed: scripted inputs for a running ssm_monitor; checks its commands"};
  std::string key_file;
  double seconds = 14.0, max_gap_ms = 100.0, contact_m = 1.15, min_rate_hz = 18.0;
  app.add_option("--key", key_file, "HMAC key file of the monitor")->required();
  app.add_option("--seconds", seconds, "how long to run (default 14)");
  app.add_option("--max-gap-ms", max_gap_ms, "largest allowed gap between the utimes of consecutive commands (default 100)");
  app.add_option("--min-rate-hz", min_rate_hz, "fewest commands per second on average (default 18)");
  app.add_option("--contact-m", contact_m, "the STOP must come while D is above this (default 1.15)");
  std::string expect_stop;
  app.add_option("--expect-stop", expect_stop,
                 "instead of the scenario checks: every command after the first second is STOP with this text "
                 "in its reason (e.g. 'clock skew')");
  CLI11_PARSE(app, argc, argv);
  Checker ck;
  std::string err;
  const auto key = ssm::core::load_key_file(key_file, err);
  if (!key) {
    std::fprintf(stderr, "monitor_feed: %s\n", err.c_str());
    return 2;
  }
  ck.key = *key;
  ck.contact_m = contact_m;
  ck.expect_stop = expect_stop;
  lcm::LCM lcm;
  if (!lcm.good()) return 2;
  lcm.subscribe("SSM_COMMAND", &Checker::on_command, &ck);
  ck.start_us = now_utime();
  // Signed as the cell's tracker and bridge would (the monitor accepts only them).
  ssm::common::MessageSigner tracker("tracker", *key, ck.start_us), bridge("robot_bridge", *key, ck.start_us);
  std::int64_t next_robot = ck.start_us, next_tracks = ck.start_us;
  std::int32_t seq = 0;
  for (;;) {
    const std::int64_t now = now_utime();
    const double t = (now - ck.start_us) * 1e-6;
    if (t >= seconds) break;
    if (now >= next_robot) {
      ssm::robot_circles_t r = ssm::test::still_tool(now, 0.5);
      bridge.publish(lcm, "ROBOT_CIRCLES", r, now);
      next_robot += 10'000;
    }
    if (now >= next_tracks) {
      ssm::track_list_t m{};
      m.utime = now;
      m.tracker_name = "monitor_feed";
      m.seq = seq++;
      m.status = ssm::track_list_t::STATUS_OK;
      ssm::track_t p = ssm::test::confirmed_person(1, person_x(t), 0.25);
      p.vx_m_s = (t >= 2.5 && t < 6.5) ? -1.0 : (t >= 7.5 && t < 11.5) ? 1.0 : 0.0;
      m.tracks.push_back(p);
      m.ntracks = 1;
      tracker.publish(lcm, "TRACKS", m, now);
      ssm::occlusion_map_t o{};
      o.utime = now;
      o.tracker_name = "monitor_feed";
      tracker.publish(lcm, "OCCLUSION", o, now);
      next_tracks += 40'000;
    }
    const std::int64_t wait = std::min(next_robot, next_tracks) - now_utime();
    lcm.handleTimeout(static_cast<int>(std::max<std::int64_t>(0, wait / 1000)));
  }
  std::printf("commands %d, bad tags %d, bad seq %d, max gap %.1f ms, STOP at D %.2f m\n", ck.count, ck.bad_tags,
              ck.bad_seq, ck.max_gap_ms, ck.stop_distance_m);
  bool ok = true;
  const auto need = [&](bool c, const char* what) {
    if (!c) {
      std::printf("FAIL: %s\n", what);
      ok = false;
    }
  };
  need(ck.count > 0, "no commands received");
  if (!expect_stop.empty()) {
    std::printf("%d commands STOP naming '%s', %d others\n", ck.expected_stops, expect_stop.c_str(), ck.unexpected);
    need(ck.expected_stops > 10 * seconds && ck.unexpected == 0, "not every command was the expected STOP");
    return ok ? 0 : 1;
  }
  need(ck.bad_tags == 0, "commands that do not verify");
  need(ck.bad_seq == 0, "seq not increasing");
  need(ck.first_is_stop, "first command is not STOP");
  need(ck.resume_before_approach, "no RESUME before the approach");
  need(ck.stop_in_time, "no STOP while the person was still beyond the contact threshold");
  need(ck.resume_after, "no RESUME after the retreat");
  need(ck.max_gap_ms <= max_gap_ms, "heartbeat gap too long");
  need(ck.count >= min_rate_hz * seconds, "too few commands (heartbeat rate)");
  return ok ? 0 : 1;
}
