// walker_eval SCENARIO [--impl legs|pcl] [--per-scan] [--config FILE]
// [--seed N] [--phase-report] [--accel-var|--meas-var|--gait-var|--gait-min-speed|--still-m X]: the
// shared pipeline on a scenario's ray-cast scans (the scanners' noise and
// dropout, as ssm_sim and scenario_log), scored against the scenario's truth
// with the MOT metrics of track_compare (core/evaluation/track_metrics), in
// one process: no logs, devices or LCM, so tuning the person layer takes
// seconds. Frames: both scanners' newest scans at every second scanner's scan
// (as the frame assembler pairs them), or with --per-scan one frame per scan
// (that scan new, the other scanner's newest held). The background is recorded
// from 25 noisy scans of the empty cell per scanner. --phase-report first
// prints the centre error by gait phase (read from the truth's feet) and by
// the legs each track measured, beside the error of the true feet's mean; the
// overrides tune the person layer without editing a config. --seed replaces
// the scenario's noise seed: the same people, another noise realisation (a
// margin that holds on one realisation only is no margin). Prints one line:
//   scenario impl mode frames MOTA MOTP IDF1 IDSW FP FN lag_events longest_lag_s
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>

#include <CLI/CLI.hpp>

#ifndef WALKER_EVAL_CORE_ONLY
#include "implementations.hpp"
#include "tracker_config.hpp"
#else
#include "ssm/core/tracking/leg_segmentation.hpp"
#endif
#include "ssm/core/evaluation/track_metrics.hpp"
#include "ssm/core/sim/human_motion.hpp"
#include "ssm/core/sim/scan_raycast.hpp"
#include "ssm/core/sim/scenario.hpp"
#include "ssm/core/tracking/tracker_pipeline.hpp"

namespace {

using namespace ssm;

core::Scan render(const core::ScannerConfig& s, const core::Scene& scene, core::TimeUs t, std::mt19937_64& rng) {
  core::BeamFan fan{s.pose, s.angle_min_rad(), s.resolution_rad, s.beam_count(), s.range_max_m};
  std::vector<double> r = core::raycast(fan, scene);
  core::apply_sensor_noise(r, s.noise_m, s.dropout_prob, s.range_min_m, s.range_max_m, rng);
  core::Scan scan;
  scan.scanner_id = s.id;
  scan.stamp_us = t;
  scan.angle_min_rad = s.angle_min_rad();
  scan.angle_increment_rad = s.resolution_rad;
  scan.ranges_m.assign(r.begin(), r.end());
  return scan;
}


// Where the centre error comes from (--phase-report): each person's nearest
// confirmed track within 0.5 m, its error along the person's heading
// (positive: ahead) and across it, binned by the gait phase read from the
// truth's feet (a foot moving more than 1 mm in 2 ms swings) and by the legs
// the track last measured; beside it the error of the true feet's midpoint.
struct PhaseStats {
  struct Bin {
    int n = 0;
    double abs_sum = 0, along_sum = 0, across2_sum = 0, mid_abs_sum = 0, mid_along_sum = 0;
  };
  std::map<std::string, Bin> bins;
  void add(const std::vector<core::HumanSpec>& humans, const std::vector<core::Track>& tracks, double t_s) {
    for (const auto& h : humans) {
      const auto a = core::human_state_at(h, t_s - 0.001), s = core::human_state_at(h, t_s),
                 b = core::human_state_at(h, t_s + 0.001);
      const core::Track* best = nullptr;
      for (const auto& tr : tracks)
        if (tr.state != core::TrackState::tentative && core::distance(tr.kf.position(), s.centre) < 0.5 &&
            (!best || core::distance(tr.kf.position(), s.centre) < core::distance(best->kf.position(), s.centre)))
          best = &tr;
      if (!best) continue;
      const int moving = (core::norm(b.legs[0].centre - a.legs[0].centre) > 1e-3) +
                         (core::norm(b.legs[1].centre - a.legs[1].centre) > 1e-3);
      const bool body_moves = core::speed(s.velocity) > 0.05;
      const char* phase = !body_moves ? (moving ? "standing-stepping" : "standing")
                          : moving == 0 ? "double-support" : moving == 1 ? "single-support" : "flight";
      const core::Point2 fwd{std::cos(s.heading_rad), std::sin(s.heading_rad)};
      const core::Point2 e = best->kf.position() - s.centre;
      const core::Point2 m = 0.5 * (s.legs[0].centre + s.legs[1].centre) - s.centre;
      const double along = e.x_m * fwd.x_m + e.y_m * fwd.y_m, across = -e.x_m * fwd.y_m + e.y_m * fwd.x_m;
      for (const std::string& key : {std::string(phase), "legs=" + std::to_string(best->leg_count), std::string("all")}) {
        Bin& bin = bins[key];
        ++bin.n;
        bin.abs_sum += core::norm(e);
        bin.along_sum += along;
        bin.across2_sum += across * across;
        bin.mid_abs_sum += core::norm(m);
        bin.mid_along_sum += m.x_m * fwd.x_m + m.y_m * fwd.y_m;
      }
    }
  }
  void print() const {
    std::printf("%-18s %6s %9s %10s %10s %12s %13s\n", "bin", "n", "mean|e|", "mean along", "rms across",
                "feet-mid |e|", "feet-mid along");
    for (const auto& [key, b] : bins)
      std::printf("%-18s %6d %9.4f %10.4f %10.4f %12.4f %13.4f\n", key.c_str(), b.n, b.abs_sum / b.n,
                  b.along_sum / b.n, std::sqrt(b.across2_sum / b.n), b.mid_abs_sum / b.n, b.mid_along_sum / b.n);
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tracks a scenario's ray-cast scans with the shared pipeline and scores them (MOT metrics)."};
  std::string scenario_file, impl = "legs";
  std::string config_file = std::string(SSM_SOURCE_DIR) + "/config/tracker/nist.yaml";
  bool per_scan = false, verbose = false, phase_report = false;
  double accel_var = -1, meas_var = -1, gait_var = -1, gait_min_speed = -1, still_m = -1;
  long long seed = -1;
  app.add_option("SCENARIO", scenario_file, "scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("--impl", impl, "legs or pcl")->capture_default_str();
  app.add_option("--config", config_file, "tracker config (its pipeline section)")->capture_default_str();
  app.add_flag("--per-scan", per_scan, "one frame per scan (the other scanners' newest held)");
  app.add_flag("-v,--verbose", verbose, "print each track's birth and death with the truth then");
  app.add_flag("--phase-report", phase_report,
               "also print the centre error by gait phase (from the truth's feet) and by legs measured");
  app.add_option("--seed", seed, "override the scenario's noise seed")->check(CLI::NonNegativeNumber);
  app.add_option("--accel-var", accel_var, "override tracks.accel_var_m2_s4");
  app.add_option("--meas-var", meas_var, "override tracks.meas_var_m2");
  app.add_option("--gait-var", gait_var, "override tracks.gait.meas_var_m2 (a walker's centre)");
  app.add_option("--gait-min-speed", gait_min_speed, "override tracks.gait.min_speed_m_s");
  app.add_option("--still-m", still_m, "override tracks.gait.still_m");
  CLI11_PARSE(app, argc, argv);
  try {
    core::Scenario sc = core::load_scenario(scenario_file);
    if (seed >= 0) sc.seed = static_cast<decltype(sc.seed)>(seed);
#ifndef WALKER_EVAL_CORE_ONLY
    tracker::TrackerConfig cfg = tracker::load_tracker_config(config_file, scenario_file);
    const auto registry = tracker::tracker_implementations();
#else
    struct {
      core::PipelineParams pipeline;
    } cfg;   // a quick build without the tracker process code: core's defaults, legs only
    const auto registry = core::core_clusterers();
#endif
    cfg.pipeline.occlusion_every_n_frames = 0;
    if (accel_var > 0) cfg.pipeline.tracks.kalman.accel_var_m2_s4 = accel_var;
    if (meas_var > 0) cfg.pipeline.tracks.kalman.meas_var_m2 = meas_var;
    if (gait_min_speed > 0) cfg.pipeline.tracks.gait.min_speed_m_s = gait_min_speed;
    if (gait_var > 0) cfg.pipeline.tracks.gait.meas_var_m2 = gait_var;
    if (still_m > 0) cfg.pipeline.tracks.gait.still_m = still_m;
    std::map<int, core::Point2> alive;
    const auto& scanners = sc.cell.scanners;
    std::vector<std::mt19937_64> rngs;
    for (std::size_t i = 0; i < scanners.size(); ++i) rngs.emplace_back(sc.seed * 1000 + i);
    core::Scene empty;
    empty.circles = sc.cell.circles;
    empty.segments = sc.cell.segments;
    core::BackgroundRecorder rec(sc.cell);
    for (int k = 0; k < 25; ++k)
      for (std::size_t i = 0; i < scanners.size(); ++i) rec.add(render(scanners[i], empty, 0, rngs[i]));
    core::TrackerPipeline pipe(sc.cell, rec.result(), cfg.pipeline,
                               registry.create(impl, cfg.pipeline.cluster));
    core::MotAccumulator acc;
    PhaseStats phase_stats;
    const core::TimeUs t0 = 1'700'000'000'000'000;
    std::vector<core::TimeUs> next;
    for (std::size_t i = 0; i < scanners.size(); ++i)
      next.push_back(t0 + core::s_to_us(static_cast<double>(i) * 0.5 / scanners[i].rate_hz));
    std::vector<std::shared_ptr<const core::Scan>> newest(scanners.size());
    std::vector<bool> fresh(scanners.size(), false);
    const core::TimeUs end = t0 + core::s_to_us(sc.duration_s);
    for (core::TimeUs t = t0; t < end; t += 1000) {
      bool any = false;
      for (std::size_t i = 0; i < scanners.size(); ++i) {
        if (t < next[i]) continue;
        next[i] += core::s_to_us(1.0 / scanners[i].rate_hz);
        core::Scene scene = empty;
        for (const auto& h : sc.humans)
          for (const auto& leg : core::human_state_at(h, core::us_to_s(t - t0)).legs) scene.circles.push_back(leg);
        newest[i] = std::make_shared<const core::Scan>(render(scanners[i], scene, t, rngs[i]));
        fresh[i] = any = true;
      }
      if (!any) continue;
      // Paired: release when the last scanner delivered (every scanner fresh).
      bool release = per_scan;
      if (!per_scan) {
        release = true;
        for (bool f : fresh) release = release && f;
      }
      if (!release) continue;
      core::Frame f;
      f.stamp_us = t;
      for (std::size_t i = 0; i < scanners.size(); ++i) {
        if (fresh[i]) f.scans.emplace_back(*newest[i]);
        else f.scans.emplace_back(std::nullopt);
        f.held.push_back(fresh[i] ? nullptr : newest[i]);
        fresh[i] = false;
      }
      const auto& out = pipe.process(f);
      if (const char* from = std::getenv("WALKER_EVAL_TRACE_FROM")) {
        const double ts = core::us_to_s(t - t0);
        if (ts >= std::atof(from) && ts <= std::atof(from) + 0.5) {
          std::printf("t=%.3f legs:", ts);
          for (const auto& l : out.legs) std::printf(" (%.2f,%.2f w%.2f)", l.centre.x_m, l.centre.y_m, l.width_m);
          std::printf("\n   tracks:");
          for (const auto& tr : pipe.tracks())
            std::printf(" %d:(%.2f,%.2f v%.2f,%.2f s%d n%d legs (%.2f,%.2f)%s (%.2f,%.2f)%s)", tr.id,
                        tr.kf.position().x_m, tr.kf.position().y_m, tr.kf.velocity().vx_m_s, tr.kf.velocity().vy_m_s,
                        static_cast<int>(tr.state), tr.leg_count, tr.legs[0].x_m, tr.legs[0].y_m,
                        tr.gait.legs[0].landed_us ? "S" : "-", tr.legs[1].x_m, tr.legs[1].y_m,
                        tr.gait.legs[1].landed_us ? "S" : "-");
          for (const auto& h : sc.humans) {
            const auto st = core::human_state_at(h, ts);
            std::printf("\n   truth %d (%.2f,%.2f) feet (%.2f,%.2f) (%.2f,%.2f)", h.id, st.centre.x_m, st.centre.y_m,
                        st.legs[0].centre.x_m, st.legs[0].centre.y_m, st.legs[1].centre.x_m, st.legs[1].centre.y_m);
          }
          std::printf("\n");
        }
      }
      core::MotFrame mf;
      mf.stamp_us = t;
      for (const auto& h : sc.humans) mf.truth.push_back({h.id, core::human_state_at(h, core::us_to_s(t - t0)).centre});
      for (const auto& tr : pipe.tracks())
        if (tr.state != core::TrackState::tentative) mf.hypotheses.push_back({tr.id, tr.kf.position()});
      acc.add(mf);
      if (phase_report) phase_stats.add(sc.humans, pipe.tracks(), core::us_to_s(t - t0));
      if (const char* e = std::getenv("WALKER_EVAL_ERROR_M"))
        for (const auto& o : mf.truth) {
          double best = 1e9;
          for (const auto& h : mf.hypotheses) best = std::min(best, core::distance(o.p, h.p));
          if (best > std::atof(e)) std::printf("%.3f truth %d nearest track %.2f m\n", core::us_to_s(t - t0), o.id, best);
        }
      if (verbose) {
        std::map<int, core::Point2> now;
        for (const auto& tr : pipe.tracks()) now[tr.id] = tr.kf.position();
        auto truth_text = [&] {
          std::string s;
          for (const auto& o : mf.truth) s += " " + std::to_string(o.id) + "@(" + std::to_string(o.p.x_m).substr(0, 5) + "," + std::to_string(o.p.y_m).substr(0, 5) + ")";
          return s;
        };
        for (const auto& [id, p] : now)
          if (!alive.count(id)) std::printf("%.3f born %d at (%.2f, %.2f); truth%s\n", core::us_to_s(t - t0), id, p.x_m, p.y_m, truth_text().c_str());
        for (const auto& [id, p] : alive)
          if (!now.count(id)) std::printf("%.3f died %d at (%.2f, %.2f)\n", core::us_to_s(t - t0), id, p.x_m, p.y_m);
        alive = std::move(now);
      }
    }
    if (phase_report) phase_stats.print();
    const auto r = acc.result();
    std::printf("%s %s %s frames=%lld MOTA=%.4f MOTP=%.4f IDF1=%.4f IDSW=%lld FP=%lld FN=%lld lag_events=%lld longest_lag_s=%.2f\n",
                sc.name.c_str(), impl.c_str(), per_scan ? "per-scan" : "paired", static_cast<long long>(r.frames),
                r.mota, r.motp_m, r.idf1, static_cast<long long>(r.id_switches),
                static_cast<long long>(r.false_positives), static_cast<long long>(r.misses),
                static_cast<long long>(r.lag_events), r.longest_lag_s);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walker_eval: %s\n", e.what());
    return 2;
  }
}
