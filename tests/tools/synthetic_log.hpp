#pragma once
// A synthetic trial log with known answers (see report_app_test.cpp for the numbers):
// GROUND_TRUTH at 100 Hz, SSM_STATUS at 10 Hz, SSM_COMMAND at 20 Hz, a junk event
// first (1 s before the trial) and one corrupt GROUND_TRUTH event.
//
// Sample i is at t = i / 100 s from the trial start T0.
// - Human distance: 4 m -> 1 m at t = 6 s (0.5 m/s) and back; again from t = 10 s
//   (1 m at 16 s, back to 4 m at 22 s).
// - TCP along x at 1 m/s; STOP at 5.0 s -> 0.1 s reaction, 5 m/s^2 braking, at rest
//   from 5.3 s (0.2 m); RESUME at 8.5 s; no STOP in the second approach.
// - Pause threshold S = 2.502 m before 10 s, 2.602 m after; C = 1.15 m.
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "ssm/ground_truth_t.hpp"
#include "ssm/ssm_command_t.hpp"
#include "ssm/ssm_status_t.hpp"

namespace ssm::test {

constexpr std::int64_t kT0 = 1'700'000'000'000'000;
constexpr std::int64_t us_at(int i_centis) { return kT0 + static_cast<std::int64_t>(i_centis) * 10'000; }

inline double distance_at(int i) {
  if (i <= 600) return 4.0 - 0.005 * i;
  if (i <= 1000) return std::min(4.0, 1.0 + 0.005 * (i - 600));
  if (i <= 1600) return 4.0 - 0.005 * (i - 1000);
  return 1.0 + 0.005 * (i - 1600);
}

inline double speed_at(int i) {
  if (i <= 510) return 1.0;
  if (i < 530) return 1.0 - 5.0 * (i - 510) * 0.01;
  if (i < 850) return 0.0;
  return 1.0;
}

inline double x_at(int i) {
  if (i <= 510) return i * 0.01;
  if (i <= 530) {
    const double u = (i - 510) * 0.01;
    return 5.1 + u - 2.5 * u * u;
  }
  if (i < 850) return 5.2;
  return 5.2 + (i - 850) * 0.01;
}

template <class Msg>
void write_event(lcm::LogFile& log, const std::string& channel, std::int64_t t, const Msg& m) {
  std::string buf(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  lcm::LogEvent ev{};
  ev.timestamp = t;
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(buf.size());
  ev.data = buf.data();
  if (log.writeEvent(&ev) != 0) throw std::runtime_error("cannot write log event");
}

inline void write_raw(lcm::LogFile& log, const std::string& channel, std::int64_t t, std::string bytes) {
  lcm::LogEvent ev{};
  ev.timestamp = t;
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(bytes.size());
  ev.data = bytes.data();
  if (log.writeEvent(&ev) != 0) throw std::runtime_error("cannot write log event");
}

// Writes samples 0..last_i (2300 = the whole two-approach trial).
inline void write_synthetic_trial(const std::string& path, int last_i = 2300) {
  lcm::LogFile log(path, "w");
  if (!log.good()) throw std::runtime_error("cannot create " + path);
  write_raw(log, "JUNK", kT0 - 1'000'000, "not an lcm message");
  for (int i = 0; i <= last_i; ++i) {
    const std::int64_t t = us_at(i);
    ssm::ground_truth_t g{};
    g.utime = t;
    g.tcp_x_m = x_at(i);
    g.tcp_y_m = 0.0;
    g.tcp_z_m = 0.8;
    g.tcp_vx_m_s = speed_at(i);
    g.tcp_speed_m_s = speed_at(i);
    g.contact_threshold_m = 1.15;
    g.min_distance_m = distance_at(i);
    g.contact_human_id = -1;
    g.nhumans = 1;
    g.humans.push_back({7, g.tcp_x_m, distance_at(i), 0.0, 0.0});
    write_event(log, "GROUND_TRUTH", t, g);
    if (i == 100) write_raw(log, "GROUND_TRUTH", t + 1, std::string(40, '\x55'));  // corrupt
    if (i % 10 == 0) {
      ssm::ssm_status_t s{};
      s.utime = t;
      s.mode = ssm::ssm_status_t::MODE_STATIC;
      s.state = (i >= 500 && i < 850) ? ssm::ssm_status_t::STATE_STOP : ssm::ssm_status_t::STATE_RUN;
      s.npairs = 2;
      s.pairs.resize(2);
      s.pairs[0].object_id = 7;
      s.pairs[0].robot_circle = "base";
      s.pairs[0].distance_m = 9.0;
      s.pairs[0].separation_m = 9.9;  // not decisive: must not be taken as S
      s.pairs[1].object_id = 7;
      s.pairs[1].robot_circle = "tool";
      s.pairs[1].distance_m = distance_at(i);
      s.pairs[1].separation_m = i < 1000 ? 2.502 : 2.602;  // off the 5 mm sample grid
      s.decisive_pair = 1;
      write_event(log, "SSM_STATUS", t, s);
    }
    if (i % 5 == 0) {
      ssm::ssm_command_t c{};
      c.utime = t;
      c.sender_seq = i / 5;
      c.sender = "ssm_monitor";
      c.op = (i >= 500 && i < 850) ? ssm::ssm_command_t::OP_STOP : ssm::ssm_command_t::OP_RESUME;
      c.object_id = -1;
      write_event(log, "SSM_COMMAND", t, c);
    }
  }
}

}  // namespace ssm::test
