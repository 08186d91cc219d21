// scenario_log SCENARIO -o OUT.lcm: renders a scenario's scans (ray cast with
// the scanners' noise and dropout, as ssm_sim does) and ground truth straight
// into an LCM log, without the device protocols, drivers or robot. For
// evaluating trackers offline on the reference scenarios (ssm_retrack +
// track_compare) when the device chain is not at hand. The first
// --empty-s seconds have no humans, so that a background can be recorded
// from the log. Scanners are staggered by half a period; scan utime is the
// measurement time and the event time 2 ms later.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "ssm/core/sim/scan_raycast.hpp"
#include "ssm/core/sim/scenario.hpp"
#include "ssm/core/base/time.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/logger/log_writer.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{"Renders a scenario's scans and ground truth into an LCM log (no devices, no robot)."};
  std::string scenario_file, out;
  double empty_s = 2.0;
  app.add_option("SCENARIO", scenario_file, "scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "output log")->required();
  app.add_option("--empty-s", empty_s, "seconds of empty cell before the scenario starts")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const core::Scenario sc = core::load_scenario(scenario_file);
    logger::LogWriter w(out);
    const core::TimeUs t0 = 1'700'000'000'000'000;
    // Events wait here until their time so that the log stays time-ordered.
    std::multimap<core::TimeUs, std::pair<std::string, std::vector<uint8_t>>> pending;
    auto write = [&](const std::string& ch, core::TimeUs t, const auto& m) {
      std::vector<uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
      m.encode(buf.data(), 0, static_cast<int>(buf.size()));
      pending.emplace(t, std::make_pair(ch, std::move(buf)));
    };
    auto flush_until = [&](core::TimeUs t) {
      while (!pending.empty() && pending.begin()->first <= t) {
        const auto& [when, ev] = *pending.begin();
        w.write(ev.first, when, ev.second.data(), ev.second.size());
        pending.erase(pending.begin());
      }
    };
    auto scene_at = [&](double ts) {
      core::Scene s;
      s.circles = sc.cell.circles;
      s.segments = sc.cell.segments;
      if (ts >= 0)
        for (const auto& h : sc.humans) {
          const auto st = core::human_state_at(h, ts);
          s.circles.push_back(st.legs[0]);
          s.circles.push_back(st.legs[1]);
        }
      return s;
    };
    std::vector<std::mt19937_64> rngs;
    std::vector<core::TimeUs> next;
    for (std::size_t i = 0; i < sc.cell.scanners.size(); ++i) {
      rngs.emplace_back(sc.seed * 1000 + i);
      next.push_back(t0 + core::s_to_us(i * 0.5 / sc.cell.scanners[i].rate_hz));
    }
    std::vector<int> seq(sc.cell.scanners.size(), 0);
    const core::TimeUs end = t0 + core::s_to_us(empty_s + sc.duration_s);
    for (core::TimeUs t = t0; t < end; t += 1000) {   // 1 ms steps
      flush_until(t);
      const double ts = core::us_to_s(t - t0) - empty_s;   // scenario time
      if ((t - t0) % 10'000 == 0) {
        ssm::ground_truth_t g{};
        g.utime = t;
        g.contact_human_id = -1;
        g.min_distance_m = -1;
        if (ts >= 0)
          for (const auto& h : sc.humans) {
            const auto st = core::human_state_at(h, ts);
            ssm::ground_truth_human_t gh{};
            gh.id = h.id;
            gh.x_m = st.centre.x_m;
            gh.y_m = st.centre.y_m;
            gh.vx_m_s = st.velocity.vx_m_s;
            gh.vy_m_s = st.velocity.vy_m_s;
            g.humans.push_back(gh);
          }
        g.nhumans = static_cast<int32_t>(g.humans.size());
        write("GROUND_TRUTH", t, g);
      }
      for (std::size_t i = 0; i < sc.cell.scanners.size(); ++i) {
        if (t < next[i]) continue;
        const auto& s = sc.cell.scanners[i];
        next[i] += core::s_to_us(1.0 / s.rate_hz);
        const int n = s.beam_count();
        core::BeamFan fan{s.pose, s.angle_min_rad(), s.resolution_rad, n, s.range_max_m};
        std::vector<double> r = core::raycast(fan, scene_at(ts));
        core::apply_sensor_noise(r, s.noise_m, s.dropout_prob, s.range_min_m, s.range_max_m, rngs[i]);
        ssm::laser_scan_t m{};
        m.utime = t;
        m.device_utime = t - t0;
        m.scanner_id = s.id;
        m.seq = seq[i]++;
        m.angle_min_rad = s.angle_min_rad();
        m.angle_increment_rad = s.resolution_rad;
        m.range_min_m = s.range_min_m;
        m.range_max_m = s.range_max_m;
        m.scan_time_s = 1.0 / s.rate_hz;
        m.nranges = n;
        m.ranges_m.assign(r.begin(), r.end());
        // Unsigned, under the drivers' default sender name: `ssm_replay --resign KEY` makes them acceptable live.
        m.sender = "scanner_" + s.id;
        write("SCAN_" + s.id, t + 2000, m);
      }
    }
    flush_until(end + 1'000'000);
    std::cerr << "scenario_log: " << sc.name << ": " << empty_s + sc.duration_s << " s written to " << out << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "scenario_log: " << e.what() << "\n";
    return 2;
  }
}
