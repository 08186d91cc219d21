#pragma once
// Offline re-tracking: runs a tracker implementation in-process over a
// recorded log, as fast as the CPU allows and deterministically (frames are
// assembled by the log's receive times, never by the wall clock), and writes
// a new log holding every original event plus the new TRACKS / OCCLUSION,
// each written right after the event that completed its frame. Original
// events on the output channels are replaced (dropped and counted).
//
// Background: from a file, `none`, `online` (a static map learned while
// tracking), or recorded from the log's first N scans of every scanner (the
// cell must have been empty then; the report says which).
//
// Ego-motion: when the log has the base's poses (BASE_POSE) and ego_motion is
// on, they are read first (a pass over the log) and every frame takes the
// base's pose at its stamp: the tracks are carried across the base's motion
// (cell_on_base: the cell frame's pose on the base) and stay published in the
// cell frame. Frames outside the poses' time span are not compensated (counted).
// With scan_odometry the base's poses come from the scans instead (a first
// pass: the cell's first scanner matched scan to scan, core ScanOdometry),
// for logs without odometry; BASE_POSE is then only reported.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "ssm/core/tracking/pcl/scan_odometry.hpp"
#include "tracker_config.hpp"

namespace ssm::tools {

struct RetrackOptions {
  std::filesystem::path log, out;
  tracker::TrackerConfig config;             // cell, tuning, scan channels
  std::string impl = "legs";
  std::string tracks_channel = "TRACKS";
  std::string occlusion_channel = "OCCLUSION";
  std::filesystem::path background_file;     // empty: record from the log
  int background_frames = 25;                // scans per scanner when recording from the log
  std::filesystem::path save_background;     // optional: write the recorded background here
  bool zero_processing_time = false;         // processing_time_us = 0 (not measured): byte-identical output
  std::string base_pose_channel = "BASE_POSE";   // the base's poses (ssm_import); empty: ignored
  bool ego_motion = true;                    // compensate the base's motion with them
  core::Pose2 cell_on_base;                  // the cell frame on the base (the scanner's mount when the cell is the laser's frame)
  bool scan_odometry = false;                // ego-motion from the scans (needs ego_motion; built with PCL)
  core::ScanOdometryParams scan_odometry_params;
};

// True when this build can estimate ego-motion from the scans (PCL).
bool scan_odometry_available();

// Receive times of a recorded log may step back by a few microseconds (the
// logger timestamps channels on several threads); steps back up to this are
// taken as jitter (the engine's time never goes back), longer ones refuse the log.
inline constexpr std::int64_t kMaxTimeBackstepUs = 100'000;

// The engine's time over a log's receive times: the running maximum. A step
// back up to kMaxTimeBackstepUs is jitter, counted; a longer one is refused.
class ReceiveClock {
 public:
  // False (and nothing changes) when t_us is more than kMaxTimeBackstepUs
  // earlier than the event before.
  bool advance(std::int64_t t_us) {
    if (started_ && t_us < prev_us_) {
      const std::int64_t back = prev_us_ - t_us;
      if (back > kMaxTimeBackstepUs) {
        refused_backstep_us_ = back;
        return false;
      }
      ++backsteps_;
      max_backstep_us_ = std::max(max_backstep_us_, back);
    }
    now_us_ = started_ ? std::max(now_us_, t_us) : t_us;
    prev_us_ = t_us;
    started_ = true;
    return true;
  }
  std::int64_t now_utime() const { return now_us_; }
  std::int64_t last_us() const { return prev_us_; }   // the last accepted event's time
  std::int64_t backsteps() const { return backsteps_; }
  std::int64_t max_backstep_us() const { return max_backstep_us_; }
  std::int64_t refused_backstep_us() const { return refused_backstep_us_; }   // of the last refusal

 private:
  bool started_ = false;
  std::int64_t prev_us_ = 0, now_us_ = 0;
  std::int64_t backsteps_ = 0, max_backstep_us_ = 0, refused_backstep_us_ = 0;
};

struct RetrackStats {
  std::int64_t events_in = 0;
  std::int64_t events_copied = 0;
  std::int64_t events_replaced = 0;          // originals on the output channels, dropped
  std::int64_t scans = 0;
  std::int64_t scan_decode_errors = 0;
  std::int64_t track_lists = 0;
  std::int64_t occlusion_maps = 0;
  std::int64_t degraded = 0, faults = 0;
  double log_duration_s = 0.0;
  double wall_s = 0.0;
  double speed_x = 0.0;                      // log duration / wall time
  std::uint64_t input_tail_bytes = 0;        // a cut-off last event of the input, ignored
  std::int64_t time_backsteps = 0;           // events earlier than the one before (jitter)
  std::int64_t max_backstep_us = 0;
  // Where the wall time went (seconds): the background (file or log), decoding
  // scans, the tracker engine, writing the output (the write system calls),
  // and the rest (reading the log, buffering events, encoding the new messages).
  double background_s = 0.0, decode_s = 0.0, track_s = 0.0, write_s = 0.0, other_s = 0.0;
  // CPU seconds of the run (one thread); log duration / CPU: the speed
  // without preemption by other processes (on a shared machine the
  // wall-clock speed varies run to run).
  double main_cpu_s = 0.0, speed_cpu_x = 0.0;
  std::string background_source;             // what the background was made from
  // BASE_POSE (a scanner on a moving base): poses read, refused (undecodable,
  // NaN, stamp not increasing), and the base's travel and turn between them.
  std::int64_t base_poses = 0, base_pose_errors = 0;
  double base_path_m = 0.0, base_turn_rad = 0.0;
  // Frames compensated with a pose, and frames outside the poses' time span
  // (not compensated); both 0 without ego-motion.
  std::int64_t frames_ego_motion = 0, frames_without_base_pose = 0;
  std::int64_t static_points = 0;            // foreground dropped by the online static map
  std::int64_t legs_below_probability = 0;   // clusters the leg classifier refused (min_leg_probability)
  std::int64_t legs_sure = 0;                // legs it was sure of (shield_leg_probability)
  // Scan odometry (scan_odometry): its scanner, its counts (scans matched,
  // rejected or with too few points keep the prediction), and the laser's
  // travel and turn as estimated.
  std::string scan_odometry_scanner;
  core::ScanOdometryCounts scan_odometry;
  double scan_odometry_path_m = 0.0, scan_odometry_turn_rad = 0.0;
};

// progress(fraction done, stats so far) is called now and then (not at every event).
using RetrackProgress = std::function<void(double, const RetrackStats&)>;

// Throws std::runtime_error / config::ConfigError on unusable input (unreadable
// or corrupt log: logger::LogError naming the file and byte offset; background
// that does not match, too few scans to record one, existing output, receive
// times that go back by more than kMaxTimeBackstepUs). A log cut off in its last
// event (a crashed logger) is re-tracked up to its last whole event.
RetrackStats run_retrack(const RetrackOptions& opt, const RetrackProgress& progress = {});

}  // namespace ssm::tools
