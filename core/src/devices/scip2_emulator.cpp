// The SCIP 2.0 device side (make_scip2_emulator, declared in scip2_link.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "ssm/core/devices/scip2.hpp"
#include "ssm/core/devices/scip2_link.hpp"

namespace ssm::core::inline devices {

namespace {

constexpr std::size_t kMaxCommandBytes = 64;  // longer without a terminator: dropped as a bad request
constexpr std::uint32_t kNoEcho = 1;          // an error code below DMIN (URG family: 0..19)

class Scip2Emulator final : public ScannerEmulator {
 public:
  explicit Scip2Emulator(const EmulatedGeometry& g) : g_(g) {
    const double res = g.resolution_rad > 0.0 ? g.resolution_rad : 2.0 * std::numbers::pi / 1440.0;
    ares_ = static_cast<int>(std::lround(2.0 * std::numbers::pi / res));
    afrt_ = static_cast<int>(std::lround(-g.angle_min_rad / res));
    amax_ = std::max(0, g.beam_count - 1);
    dmin_mm_ = static_cast<int>(std::lround(g.range_min_m * 1000.0));
    dmax_mm_ = static_cast<int>(std::lround(g.range_max_m * 1000.0));
    scan_rpm_ = static_cast<int>(std::lround(g.rate_hz * 60.0));
  }

  std::string on_bytes(std::string_view bytes) override {
    std::string out;
    for (const char c : bytes) {
      if (c != '\n' && c != '\r') {
        if (line_.size() < kMaxCommandBytes) line_.push_back(c);
        else overlong_ = true;
        continue;
      }
      if (overlong_) {
        ++bad_requests_;
        out += scip2::format_reply(line_, "0E");
      } else if (!line_.empty()) {  // CR LF: the LF ends nothing
        out += command(line_);
      }
      line_.clear();
      overlong_ = false;
    }
    return out;
  }
  bool streaming() const override { return streaming_; }
  std::uint64_t bad_requests() const override { return bad_requests_; }

  std::string scan_bytes(const EmulatedScan& s) override {
    last_device_ms_ = s.device_transmission_us / 1000;  // TM1 answers from it: no clock of its own
    if (!streaming_) return {};
    if (skip_ > 0) {
      --skip_;
      return {};
    }
    skip_ = scan_.interval;
    ranges_.clear();
    intensities_.clear();
    for (int step = scan_.start_step; step <= scan_.end_step; step += scan_.cluster) {
      // A cluster reports its nearest echo.
      std::uint32_t mm = 0, in = 0;
      for (int k = step; k < std::min(step + scan_.cluster, scan_.end_step + 1); ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (i >= s.ranges_m.size() || s.ranges_m[i] <= 0.0) continue;
        const auto v = static_cast<std::uint32_t>(std::lround(s.ranges_m[i] * 1000.0));
        if (mm == 0 || v < mm) {
          mm = v;
          in = i < s.intensities.size() ? static_cast<std::uint32_t>(std::lround(std::max(0.0f, s.intensities[i]))) : 0;
        }
      }
      ranges_.push_back(mm == 0 ? kNoEcho : std::min<std::uint32_t>(mm, 0x3FFFF));
      intensities_.push_back(std::min<std::uint32_t>(in, 0x3FFFF));
    }
    scip2::ScanCommand echo = scan_;
    if (scan_.scans > 0) {
      echo.scans = --remaining_;
      if (remaining_ == 0) streaming_ = false;
    }
    const auto stamp_ms = static_cast<std::uint32_t>((s.device_scan_us / 1000) % (std::uint64_t{1} << 24));
    return scip2::format_scan(echo, stamp_ms, ranges_, intensities_);
  }

 private:
  std::string command(const std::string& cmd) {
    if (cmd == "VV")
      return scip2::format_reply(cmd, "00",
                                 {scip2::parameter_line("VEND", "Hokuyo Automatic Co., Ltd."),
                                  scip2::parameter_line("PROD", "SOKUIKI Sensor UST-10LX (ssm_sim)"),
                                  scip2::parameter_line("FIRM", "1.0.0"), scip2::parameter_line("PROT", "SCIP 2.0"),
                                  scip2::parameter_line("SERI", std::string("H").append(std::to_string(g_.serial)))});
    if (cmd == "PP")
      return scip2::format_reply(
          cmd, "00",
          {scip2::parameter_line("MODL", "UST-10LX"), scip2::parameter_line("DMIN", std::to_string(dmin_mm_)),
           scip2::parameter_line("DMAX", std::to_string(dmax_mm_)), scip2::parameter_line("ARES", std::to_string(ares_)),
           scip2::parameter_line("AMIN", "0"), scip2::parameter_line("AMAX", std::to_string(amax_)),
           scip2::parameter_line("AFRT", std::to_string(afrt_)), scip2::parameter_line("SCAN", std::to_string(scan_rpm_))});
    if (cmd == "BM") {
      const bool was_on = std::exchange(laser_on_, true);
      return scip2::format_reply(cmd, was_on ? "02" : "00");
    }
    if (cmd == "QT") {
      laser_on_ = streaming_ = false;
      return scip2::format_reply(cmd, "00");
    }
    // TM0 enters the time-adjust mode, TM2 leaves it (02/03: already in/out), TM1 reads the clock in it (04: not in it).
    if (cmd == "TM0" || cmd == "TM2") {
      const bool enter = cmd == "TM0";
      const bool already = time_mode_ == enter;
      time_mode_ = enter;
      return scip2::format_reply(cmd, already ? (enter ? "02" : "03") : "00");
    }
    if (cmd == "TM1") {
      if (!time_mode_) return refuse(cmd, "04");
      std::string t;
      scip2::encode_chars(static_cast<std::uint32_t>(last_device_ms_ % (std::uint64_t{1} << 24)), 4, t);
      return scip2::format_reply(cmd, "00", {scip2::with_checksum(t)});
    }
    if (cmd.rfind("MD", 0) == 0 || cmd.rfind("ME", 0) == 0) {
      const auto c = scip2::parse_scan_command(cmd);
      if (!c) return refuse(cmd, "01");
      if (c->end_step < c->start_step) return refuse(cmd, "05");
      if (c->start_step < 0 || c->end_step > amax_) return refuse(cmd, "04");
      scan_ = *c;
      remaining_ = c->scans;
      skip_ = 0;
      streaming_ = laser_on_ = true;
      return scip2::format_reply(cmd, "00");
    }
    return refuse(cmd, "0E");
  }
  std::string refuse(const std::string& cmd, std::string_view status) {
    ++bad_requests_;
    return scip2::format_reply(cmd, status);
  }

  EmulatedGeometry g_;
  int ares_ = 1440, afrt_ = 0, amax_ = 0, dmin_mm_ = 0, dmax_mm_ = 0, scan_rpm_ = 0;
  std::string line_;
  bool overlong_ = false;
  bool laser_on_ = false, streaming_ = false, time_mode_ = false;
  scip2::ScanCommand scan_;
  int remaining_ = 0, skip_ = 0;
  std::uint64_t last_device_ms_ = 0;
  std::vector<std::uint32_t> ranges_, intensities_;
  std::uint64_t bad_requests_ = 0;
};

}  // namespace

std::unique_ptr<ScannerEmulator> make_scip2_emulator(const EmulatedGeometry& geometry) {
  return std::make_unique<Scip2Emulator>(geometry);
}

}  // namespace ssm::core::devices
