// ssm_retrack LOG -o OUT.lcm --impl NAME: offline re-tracking of a recorded log.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "implementations.hpp"
#include "retrack.hpp"
#include "ssm/common/process.hpp"
#include "ssm/core/base/config.hpp"
#include "ssm/core/tracking/pcl/scan_odometry.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{
      "Offline re-tracking (docs/DESIGN.md#tracker-pipeline): runs a tracker implementation in-process over an LCM log,\n"
      "deterministically and as fast as the CPU allows, and writes OUT with every original event plus\n"
      "the new TRACKS and OCCLUSION (originals on those channels are replaced). Progress on stderr.\n"
      "Exit status: 0 done, 2 unusable input."};
  std::string log, out, impl = "legs", config_file = "config/tracker/nist.yaml", cell_file, background,
                        save_background, tracks = "TRACKS", occlusion = "OCCLUSION", log_level = "info";
  int frames = 25, occl_every = -1;
  bool quiet = false, zero_time = false;
  app.add_option("LOG", log, "input LCM log")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "output LCM log (never overwritten)")->required();
  app.add_option("--impl", impl, "tracker implementation")->capture_default_str();
  app.add_option("--config", config_file, "tracker configuration (cell, tuning, scan channels)")
      ->capture_default_str();
  app.add_option("--cell", cell_file, "cell config or scenario replacing the configuration's cell");
  app.add_option("--tracks-channel", tracks, "channel of the new track lists")->capture_default_str();
  app.add_option("--occlusion-channel", occlusion, "channel of the new occlusion maps")->capture_default_str();
  app.add_option("--background", background,
                 "background file, 'none' (every echo inside the protected area is foreground: a cell that "
                 "cannot be recorded empty, a moving base) or 'online' (the same, less what a static map learned "
                 "while tracking holds: the configuration's static_map section); without it the background is "
                 "recorded from the log's first scans");
  app.add_option("--background-frames", frames,
                 "scans per scanner recorded from the start of the log when no --background is given "
                 "(the cell must be empty then)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--save-background", save_background, "write the background recorded from the log here");
  app.add_option("--occlusion-every", occl_every,
                 "dynamic occlusion every N-th frame, 0 = off (default: the configuration's)")
      ->check(CLI::NonNegativeNumber);
  std::string base_pose_channel = "BASE_POSE";
  app.add_option("--base-pose-channel", base_pose_channel,
                 "the base's poses (ssm_import's BASE_POSE): the base's motion is compensated and reported; "
                 "\"\": ignored")
      ->capture_default_str();
  bool no_ego_motion = false;
  app.add_flag("--no-ego-motion", no_ego_motion,
               "report the base's poses but do not compensate its motion (the same as --ego-motion none)");
  std::string ego_motion = "base-pose";
  app.add_option("--ego-motion", ego_motion,
                 "where the base's motion comes from: 'base-pose' (the log's BASE_POSE, when it has any), 'scan' "
                 "(estimated from the cell's first scanner, scan matched to scan: a log without odometry; "
                 "BASE_POSE is then only reported) or 'none'")
      ->check(CLI::IsMember({"base-pose", "scan", "none"}))
      ->capture_default_str();
  core::ScanOdometryParams so;
  double so_keyframe_deg = core::rad_to_deg(so.keyframe_angle_rad);
  app.add_option("--scan-keyframe-m", so.keyframe_distance_m,
                 "scan odometry: a new keyframe after this travel since the last one")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-keyframe-deg", so_keyframe_deg, "scan odometry: ... or after this turn")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-inlier-m", so.icp.inlier_distance_m,
                 "scan odometry: a point within this of the keyframe's is an inlier of the fit")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-max-rms-m", so.icp.max_rms_m,
                 "scan odometry: a fit with a larger residual over its inliers is rejected (the prediction kept)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  double so_max_correction_deg = core::rad_to_deg(so.max_correction_rad);
  app.add_option("--scan-correspondence-m", so.icp.max_correspondence_m,
                 "scan odometry: ICP pairs points up to this far apart")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-max-correction-m", so.max_correction_m,
                 "scan odometry: a fit farther than this from the constant-velocity prediction is rejected")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-max-correction-deg", so_max_correction_deg, "scan odometry: ... or turned more than this from it")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-velocity-gain", so.velocity_gain,
                 "scan odometry: weight of the newest matched motion in the velocity (1: the last motion alone)")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--scan-local-map", so.local_map_keyframes,
                 "scan odometry: each scan is matched to this many of the newest keyframes")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-min-range-m", so.min_range_m,
                 "scan odometry: echoes nearer than this are not matched (a followed person; 0: all are)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--scan-min-points", so.min_points, "scan odometry: a scan with fewer echoes is not matched")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--scan-velocity-kept", so.velocity_kept_unmatched,
                 "scan odometry: the velocity is multiplied by this at each scan not matched (1: the prediction "
                 "carries on at constant velocity)")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--scan-min-inliers", so.icp.min_inlier_fraction,
                 "scan odometry: a fit with a smaller fraction of inliers is rejected")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  std::vector<double> cell_on_base;
  app.add_option("--cell-on-base", cell_on_base,
                 "X Y YAW_DEG: the cell frame's pose on the base (the laser's mount on base_link when the cell is "
                 "the laser's frame; default the base's own frame)")
      ->expected(3);
  app.add_flag("--zero-processing-time", zero_time,
               "write processing_time_us = 0 in the new TRACKS, so that two runs give byte-identical files "
               "(track_compare's processing-time percentiles are then 0)");
  app.add_flag("-q,--quiet", quiet, "no progress line");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  common::setup_logging("ssm_retrack", log_level);

  tools::RetrackOptions opt;
  try {
    opt.config = tracker::load_tracker_config(
        config_file, cell_file.empty() ? std::nullopt : std::optional<std::filesystem::path>(cell_file));
  } catch (const config::ConfigError& e) {
    spdlog::critical("invalid configuration:\n{}", e.what());
    return 2;
  }
  if (!tracker::tracker_implementations().has(impl)) {
    spdlog::critical("unknown implementation '{}'", impl);
    return 2;
  }
  if (occl_every >= 0) opt.config.pipeline.occlusion_every_n_frames = occl_every;
  opt.log = log;
  opt.out = out;
  opt.impl = impl;
  opt.tracks_channel = tracks;
  opt.occlusion_channel = occlusion;
  opt.background_file = background;
  opt.background_frames = frames;
  opt.save_background = save_background;
  opt.zero_processing_time = zero_time;
  opt.base_pose_channel = base_pose_channel;
  opt.ego_motion = !no_ego_motion && ego_motion != "none";
  opt.scan_odometry = ego_motion == "scan";
  so.keyframe_angle_rad = core::deg_to_rad(so_keyframe_deg);
  so.max_correction_rad = core::deg_to_rad(so_max_correction_deg);
  opt.scan_odometry_params = so;
  if (opt.scan_odometry && !tools::scan_odometry_available()) {
    spdlog::critical("--ego-motion scan needs PCL, which this build has not");
    return 2;
  }
  if (!cell_on_base.empty())
    opt.cell_on_base = {cell_on_base[0], cell_on_base[1], cell_on_base[2] * std::numbers::pi / 180.0};
  auto progress = [&](double f, const tools::RetrackStats& s) {
    if (quiet) return;
    std::fprintf(stderr, "\rssm_retrack: %5.1f %%  %lld scans  %lld track lists", 100.0 * f,
                 static_cast<long long>(s.scans), static_cast<long long>(s.track_lists));
    if (f >= 1.0) std::fprintf(stderr, "\n");
  };
  try {
    const auto s = tools::run_retrack(opt, progress);
    if (s.input_tail_bytes > 0)
      spdlog::warn("{}: last {} bytes are a cut-off event (ignored)", log, s.input_tail_bytes);
    std::fprintf(stderr,
                 "ssm_retrack: %s on %s: background %s\n"
                 "  %lld events in, %lld copied, %lld replaced; %lld scans (%lld undecodable)\n"
                 "  %lld track lists on %s (%lld degraded, %lld fault), %lld occlusion maps on %s\n"
                 "  %.2f s of log in %.3f s: %.0fx real time\n"
                 "  time: background %.3f s, decode %.3f s, track %.3f s, write %.3f s, reading and the rest %.3f s\n"
                 "  CPU: %.3f s reading, writing and tracking (%.0fx real time)\n"
                 "  receive times stepping back (jitter, tolerated): %lld, largest %lld us\n",
                 impl.c_str(), log.c_str(), s.background_source.c_str(), static_cast<long long>(s.events_in),
                 static_cast<long long>(s.events_copied), static_cast<long long>(s.events_replaced),
                 static_cast<long long>(s.scans), static_cast<long long>(s.scan_decode_errors),
                 static_cast<long long>(s.track_lists), tracks.c_str(), static_cast<long long>(s.degraded),
                 static_cast<long long>(s.faults), static_cast<long long>(s.occlusion_maps), occlusion.c_str(),
                 s.log_duration_s, s.wall_s, s.speed_x, s.background_s, s.decode_s, s.track_s,
                 s.write_s, s.other_s, s.main_cpu_s, s.speed_cpu_x,
                 static_cast<long long>(s.time_backsteps),
                 static_cast<long long>(s.max_backstep_us));
    if (s.base_poses > 0 || s.base_pose_errors > 0) {
      std::fprintf(stderr, "  %s: %lld base poses (%lld refused), the base travelled %.2f m and turned %.1f deg\n",
                   opt.base_pose_channel.c_str(), static_cast<long long>(s.base_poses),
                   static_cast<long long>(s.base_pose_errors), s.base_path_m, s.base_turn_rad * 180.0 / std::numbers::pi);
      if (opt.scan_odometry && opt.ego_motion)
        std::fprintf(stderr, "  (BASE_POSE only reported: the ego-motion is the scan odometry's)\n");
      else if (s.frames_ego_motion > 0 || s.frames_without_base_pose > 0)
        std::fprintf(stderr, "  ego-motion: %lld frames compensated, %lld frames without a base pose (not compensated)\n",
                     static_cast<long long>(s.frames_ego_motion), static_cast<long long>(s.frames_without_base_pose));
      else if (s.base_path_m > 0.05 || std::abs(s.base_turn_rad) > 0.05)
        spdlog::warn("the base moves and its motion is not compensated (--no-ego-motion): tracks are in the moving "
                     "scanner's frame (tools/ssm_retrack/README.md)");
      if (s.frames_without_base_pose > 0 && !opt.scan_odometry)
        spdlog::warn("{} frames outside the base poses' time span: their base motion is not compensated",
                     s.frames_without_base_pose);
    }
    if (opt.ego_motion && opt.scan_odometry) {
      const auto& c = s.scan_odometry;
      std::fprintf(stderr,
                   "  scan odometry (%s): %lld scans, %lld matched, %lld rejected and %lld with too few points "
                   "(the prediction kept), %lld keyframes (%lld after rejections); the laser travelled %.2f m "
                   "and turned %.1f deg\n",
                   s.scan_odometry_scanner.c_str(), static_cast<long long>(c.scans), static_cast<long long>(c.matched),
                   static_cast<long long>(c.rejected), static_cast<long long>(c.too_few_points),
                   static_cast<long long>(c.keyframes), static_cast<long long>(c.rekeys), s.scan_odometry_path_m,
                   s.scan_odometry_turn_rad * 180.0 / std::numbers::pi);
      std::fprintf(stderr, "  ego-motion: %lld frames compensated, %lld frames without a pose (not compensated)\n",
                   static_cast<long long>(s.frames_ego_motion), static_cast<long long>(s.frames_without_base_pose));
    }
    if (opt.background_file == core::kOnlineBackground)
      std::fprintf(stderr, "  static map: %lld foreground points dropped in occupied cells\n",
                   static_cast<long long>(s.static_points));
    if (s.legs_below_probability > 0 || s.legs_sure > 0)
      std::fprintf(stderr, "  leg classifier: %lld clusters below min_leg_probability (no legs), %lld legs at least "
                   "shield_leg_probability\n",
                   static_cast<long long>(s.legs_below_probability), static_cast<long long>(s.legs_sure));
    return 0;
  } catch (const config::ConfigError& e) {
    spdlog::critical("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 2;
  }
}
