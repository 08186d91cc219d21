#include "calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ssm::tools {

std::vector<core::Point2> background_points(const core::ScannerBackground& s, bool robot_frame) {
  std::vector<core::Point2> pts;
  for (int i = 0; i < static_cast<int>(s.ranges_m.size()); ++i) {
    const float r = s.ranges_m[i];
    if (!(r > 0.0f)) continue;
    const double a = s.angle_min_rad + i * s.angle_increment_rad;
    const core::Point2 local{r * std::cos(a), r * std::sin(a)};
    pts.push_back(robot_frame ? core::transform(s.pose, local) : local);
  }
  return pts;
}

ScannerCalibration calibrate_scanners(const core::Background& source_bg, const std::string& source_id,
                                      const core::Background& target_bg, const std::string& target_id,
                                      const std::optional<core::Pose2>& guess, const core::IcpParams& params) {
  const auto* src = source_bg.find(source_id);
  const auto* tgt = target_bg.find(target_id);
  if (!src) throw std::invalid_argument("no scanner '" + source_id + "' in the source background");
  if (!tgt) throw std::invalid_argument("no scanner '" + target_id + "' in the target background");
  ScannerCalibration c;
  c.guess = guess.value_or(src->pose);
  const auto source = background_points(*src, false), target = background_points(*tgt, true);
  c.icp = core::icp_register_2d(source, target, c.guess, params);
  // Refine from the coarse fit with correspondences no farther than the inlier
  // distance: surfaces only one scanner sees no longer pull the fit.
  if (c.icp.converged && c.icp.inlier_fraction >= params.min_inlier_fraction) {
    core::IcpParams fine = params;
    fine.max_correspondence_m = std::min(params.max_correspondence_m, params.inlier_distance_m);
    const auto refined = core::icp_register_2d(source, target, c.icp.pose, fine);
    if (refined.converged && refined.rms_m <= c.icp.rms_m) c.icp = refined;
  }
  c.moved_m = std::hypot(c.icp.pose.x_m - c.guess.x_m, c.icp.pose.y_m - c.guess.y_m);
  c.turned_deg = std::abs(core::rad_to_deg(core::wrap_angle(c.icp.pose.yaw_rad - c.guess.yaw_rad)));
  return c;
}

PointPairs read_point_pairs(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot open '" + csv.string() + "'");
  PointPairs pp;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::string where = csv.string() + ":" + std::to_string(n) + ": ";
    if (!header) {
      if (line != "tracker_x_m,tracker_y_m,robot_x_m,robot_y_m")
        throw std::runtime_error(where + "expected header tracker_x_m,tracker_y_m,robot_x_m,robot_y_m");
      header = true;
      continue;
    }
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        const double d = std::stod(cell, &used);
        if (cell.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(d))
          throw std::invalid_argument(cell);
        v.push_back(d);
      } catch (const std::exception&) {
        throw std::runtime_error(where + "not a number: '" + cell + "'");
      }
    }
    if (v.size() != 4) throw std::runtime_error(where + "expected 4 values, got " + std::to_string(v.size()));
    pp.tracker.push_back({v[0], v[1]});
    pp.robot.push_back({v[2], v[3]});
  }
  if (!header) throw std::runtime_error(csv.string() + ": empty (no header)");
  return pp;
}

std::string format_scanner_calibration(const ScannerCalibration& c, const std::string& source_id,
                                       const std::string& target_id) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(4);
  o << "scanner '" << source_id << "' registered onto '" << target_id << "' (robot frame)\n"
    << "  guess:    x " << c.guess.x_m << " m, y " << c.guess.y_m << " m, yaw "
    << core::rad_to_deg(c.guess.yaw_rad) << " deg\n"
    << "  result:   x " << c.icp.pose.x_m << " m, y " << c.icp.pose.y_m << " m, yaw "
    << core::rad_to_deg(c.icp.pose.yaw_rad) << " deg\n"
    << "  moved from guess: " << c.moved_m << " m, " << c.turned_deg << " deg\n"
    << "  residual: rms " << c.icp.rms_m << " m over " << 100.0 * c.icp.inlier_fraction
    << " % inliers, converged " << (c.icp.converged ? "yes" : "no") << "\n"
    << "  verdict:  " << (c.icp.ok ? "OK" : "REJECTED: " + c.icp.problem) << "\n";
  return o.str();
}

std::string format_rigid_fit(const core::RigidFit& fit, const PointPairs& pairs) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(4);
  o << "tracker -> robot: x " << fit.transform.x_m << " m, y " << fit.transform.y_m << " m, yaw "
    << core::rad_to_deg(fit.transform.yaw_rad) << " deg\n"
    << "pair  tracker_x  tracker_y  robot_x  robot_y  residual_m\n";
  for (std::size_t i = 0; i < fit.residuals_m.size(); ++i)
    o << i + 1 << "  " << pairs.tracker[i].x_m << "  " << pairs.tracker[i].y_m << "  " << pairs.robot[i].x_m
      << "  " << pairs.robot[i].y_m << "  " << fit.residuals_m[i] << "\n";
  o << "rms " << fit.rms_m << " m, max " << fit.max_m << " m\n";
  return o.str();
}

}  // namespace ssm::tools
