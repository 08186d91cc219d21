// rogue_publisher: an outsider on the cell network, for the integration test
// tests/integration/test_rogue_inputs.sh. It forges the messages that would let
// the robot run while a person stands next to it, in every form an attacker or
// a misconfigured host could send them, cycling through:
//   1. unsigned, claiming the real sender's name;
//   2. signed with a wrong key (--wrong-key-file), claiming the real sender's name;
//   3. validly signed with the cell key (--key-file) under another name ("rogue").
// Attacks (--attack):
//   tracks  "nobody here" on TRACKS (status OK, no tracks) and an empty OCCLUSION,
//           stamped --ahead-ms in the future;
//   scan    an empty room on SCAN_<--scanner> (every beam at range_max: no echo
//           in the cell), 1081 beams, stamped ahead;
//   robot   ROBOT_CIRCLES with the robot 100 m away, at rest, stamped ahead.
// Timing: it waits for the first message on --after-channel (GROUND_TRUTH: the
// simulated cell has started), then publishes at --rate-hz from --start-s to
// --end-s after it.
// Prints one line when it starts and one when it stops (with the count).
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "ssm/common/clock.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/core/base/key_file.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/occlusion_map_t.hpp"
#include "ssm/robot_circles_t.hpp"
#include "ssm/track_list_t.hpp"

namespace {

// One form of forgery per period, the same for every channel of that period.
struct Forger {
  lcm::LCM& lcm;
  std::string real_sender;
  ssm::common::MessageSigner impostor;  // the real sender's name, a wrong key
  ssm::common::MessageSigner rogue;     // the cell key, another name
  std::int64_t periods = 0;

  template <typename Msg>
  void publish(const std::string& channel, Msg msg, std::int64_t now_utime) {
    switch (periods % 3) {
      case 0:  // unsigned
        msg.sender = real_sender;
        msg.sender_seq = now_utime + 3'600'000'000LL;  // above anything the real sender used
        msg.sent_utime = now_utime;
        lcm.publish(channel, &msg);
        break;
      case 1: impostor.publish(lcm, channel, msg, now_utime); break;
      default: rogue.publish(lcm, channel, msg, now_utime); break;
    }
  }
};

ssm::laser_scan_t empty_room(const std::string& id, std::int64_t utime) {
  ssm::laser_scan_t s{};
  s.utime = utime;
  s.scanner_id = id;
  s.angle_min_rad = -135.0 * M_PI / 180.0;
  s.angle_increment_rad = 0.25 * M_PI / 180.0;
  s.range_min_m = 0.05;
  s.range_max_m = 20.0;
  s.scan_time_s = 0.04;
  s.ranges_m.assign(1081, 20.0f);
  s.nranges = 1081;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rogue_publisher: forged safety inputs for the integration tests"};
  std::string attack, key_file, wrong_key_file, scanner = "left", after_channel = "GROUND_TRUTH";
  double start_s = 6.0, end_s = 1e9, rate_hz = 200.0, ahead_ms = 30.0;
  app.add_option("--attack", attack, "tracks | scan | robot")->required()->check(CLI::IsMember({"tracks", "scan", "robot"}));
  app.add_option("--key-file", key_file, "the cell key (for the validly signed messages under another name)")->required();
  app.add_option("--wrong-key-file", wrong_key_file, "another key (for the forged tags)")->required();
  app.add_option("--scanner", scanner, "scanner id for --attack scan (default left)");
  app.add_option("--after-channel", after_channel, "times count from the first message on this channel (default GROUND_TRUTH)");
  app.add_option("--start-s", start_s, "start this long after that first message (default 6)");
  app.add_option("--end-s", end_s, "stop this long after it (default: when killed)");
  app.add_option("--rate-hz", rate_hz, "messages per second (default 200)");
  app.add_option("--ahead-ms", ahead_ms, "stamp utime this far in the future (default 30)");
  CLI11_PARSE(app, argc, argv);

  std::string err;
  const auto key = ssm::core::load_key_file(key_file, err);
  const auto wrong = key ? ssm::core::load_key_file(wrong_key_file, err) : std::nullopt;
  if (!key || !wrong) {
    std::fprintf(stderr, "rogue_publisher: %s\n", err.c_str());
    return 2;
  }
  lcm::LCM lcm;
  if (!lcm.good()) return 2;
  ssm::common::SystemClock clock;
  std::int64_t t0_mono = 0;
  struct Start {
    std::int64_t* t0;
    const ssm::common::Clock* clock;
    void on(const lcm::ReceiveBuffer*, const std::string&) {
      if (*t0 == 0) *t0 = clock->now_mono();
    }
  } start{&t0_mono, &clock};
  lcm::Subscription* sub = lcm.subscribe(after_channel, &Start::on, &start);
  while (t0_mono == 0) lcm.handleTimeout(100);
  lcm.unsubscribe(sub);

  const std::int64_t seq0 = clock.now_utime() + 3'600'000'000LL;  // far above the real senders
  const std::string real_sender = attack == "tracks" ? "tracker" : attack == "scan" ? "scanner_" + scanner : "robot_bridge";
  Forger forger{lcm, real_sender, ssm::common::MessageSigner(real_sender, *wrong, seq0),
                ssm::common::MessageSigner("rogue", *key, seq0)};
  const std::int64_t period_us = static_cast<std::int64_t>(1e6 / rate_hz);
  const std::int64_t begin = t0_mono + static_cast<std::int64_t>(start_s * 1e6);
  const std::int64_t end = t0_mono + static_cast<std::int64_t>(std::min(end_s, 1e6) * 1e6);
  while (clock.now_mono() < begin) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::printf("rogue_publisher: %s attack starts\n", attack.c_str());
  std::fflush(stdout);
  std::int64_t next = clock.now_mono();
  while (clock.now_mono() < end) {
    const std::int64_t now = clock.now_utime();
    const std::int64_t stamp = now + static_cast<std::int64_t>(ahead_ms * 1000);
    if (attack == "tracks") {
      ssm::track_list_t t{};
      t.utime = stamp;
      t.tracker_name = "legs";
      t.status = ssm::track_list_t::STATUS_OK;
      forger.publish("TRACKS", t, now);
      ssm::occlusion_map_t o{};
      o.utime = stamp;
      o.tracker_name = "legs";
      forger.publish("OCCLUSION", o, now);
    } else if (attack == "scan") {
      forger.publish("SCAN_" + scanner, empty_room(scanner, stamp), now);
    } else {
      ssm::robot_circles_t r{};
      r.utime = stamp;
      r.commanded_speed_m_s = 1.0;
      r.speed_override = 1.0;
      ssm::robot_circle_t c{};
      c.name = "tool";
      c.x_m = 100.0;
      c.radius_m = 0.15;
      r.circles = {c};
      r.ncircles = 1;
      forger.publish("ROBOT_CIRCLES", r, now);
    }
    ++forger.periods;
    next += period_us;
    const std::int64_t wait_us = next - clock.now_mono();
    if (wait_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(wait_us));
  }
  std::printf("rogue_publisher: %s attack ends after %lld periods\n", attack.c_str(),
              static_cast<long long>(forger.periods));
  return 0;
}
