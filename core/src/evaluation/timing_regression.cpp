#include "ssm/core/evaluation/timing_regression.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "ssm/core/base/student_t.hpp"

namespace ssm::core::inline evaluation {

namespace {

std::string trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}

struct LinearFit {
  Eigen::VectorXd beta;
  Eigen::MatrixXd cov;
};

// Ordinary least squares with the coefficient covariance sigma^2 (X^T X)^-1.
std::optional<LinearFit> least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < x.cols()) return std::nullopt;
  LinearFit f;
  f.beta = qr.solve(y);
  const double dof = static_cast<double>(x.rows() - x.cols());
  const double sigma2 = (y - x * f.beta).squaredNorm() / dof;
  f.cov = sigma2 * (x.transpose() * x).inverse();
  return f;
}

}  // namespace

StopCsvResult parse_stop_csv(const std::string& text) {
  StopCsvResult res;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto cells = split(line);
    if (!header) {
      if (cells != std::vector<std::string>{"speed", "beam_stop", "sensor_stop"}) {
        res.error = "line " + std::to_string(line_no) + ": header must be 'speed,beam_stop,sensor_stop'";
        return res;
      }
      header = true;
      continue;
    }
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (cells.size() != 3) {
      res.error = where + "expected 3 cells, got " + std::to_string(cells.size());
      return res;
    }
    StopRun run;
    if (!parse_number(cells[0], run.speed_mm_s) || !(run.speed_mm_s > 0.0)) {
      res.error = where + "speed must be a positive number (mm/s), got '" + cells[0] + "'";
      return res;
    }
    const char* names[] = {"beam_stop", "sensor_stop"};
    for (int k = 0; k < 2; ++k) {
      if (cells[k + 1].empty()) continue;
      double v = 0.0;
      if (!parse_number(cells[k + 1], v)) {
        res.error = where + names[k] + " must be a number (mm) or empty, got '" + cells[k + 1] + "'";
        return res;
      }
      (k == 0 ? run.beam_stop_mm : run.sensor_stop_mm) = v;
    }
    res.runs.push_back(run);
  }
  if (!header) res.error = "empty CSV: header 'speed,beam_stop,sensor_stop' missing";
  return res;
}

TimingResult fit_stop_positions(const std::vector<StopRun>& runs, const TimingOptions& opt) {
  TimingResult res;
  if (!(opt.confidence > 0.5 && opt.confidence < 1.0)) {
    res.error = "confidence must be in (0.5, 1)";
    return res;
  }
  TimingFit f;
  double vmax = 0.0;
  for (const auto& r : runs) vmax = std::max(vmax, r.speed_mm_s);
  f.v100_mm_s = opt.v100_mm_s.value_or(vmax);
  if (!(f.v100_mm_s > 0.0)) {
    res.error = "no runs (V_100 unknown)";
    return res;
  }
  // Beam stops: P = b0 + b1 i + b2 i^2.
  std::vector<const StopRun*> beam, paired;
  for (const auto& r : runs) {
    if (r.beam_stop_mm) beam.push_back(&r);
    if (r.beam_stop_mm && r.sensor_stop_mm) paired.push_back(&r);
  }
  f.beam_runs = static_cast<int>(beam.size());
  f.paired_runs = static_cast<int>(paired.size());
  if (f.beam_runs < 4) {
    res.error = "too few beam_stop runs: " + std::to_string(f.beam_runs) +
                " (need at least 4 for a quadratic fit with an error estimate)";
    return res;
  }
  if (f.paired_runs < 3) {
    res.error = "too few runs with both beam_stop and sensor_stop: " + std::to_string(f.paired_runs) +
                " (need at least 3 for the detection-time fit)";
    return res;
  }
  Eigen::MatrixXd x(beam.size(), 3);
  Eigen::VectorXd y(beam.size());
  for (std::size_t k = 0; k < beam.size(); ++k) {
    const double i = beam[k]->speed_mm_s / f.v100_mm_s;
    x.row(k) << 1.0, i, i * i;
    y(k) = *beam[k]->beam_stop_mm;
  }
  const auto q = least_squares(x, y);
  if (!q) {
    res.error = "beam_stop fit is degenerate (need at least 3 distinct speeds)";
    return res;
  }
  // Travel direction: where the stop at full speed lies relative to the trigger point.
  const double travel = q->beta(1) + q->beta(2);
  if (travel == 0.0) {
    res.error = "beam_stop positions do not change with speed";
    return res;
  }
  f.travel_sign = travel > 0.0 ? 1 : -1;
  f.c0_mm = q->beta(0);
  f.c1_mm = f.travel_sign * q->beta(1);
  f.c2_mm = f.travel_sign * q->beta(2);
  f.se_c1_mm = std::sqrt(q->cov(1, 1));
  f.se_c2_mm = std::sqrt(q->cov(2, 2));
  if (f.c1_mm < 0.0) {
    res.error = "fit implies a negative reaction time (c1 = " + std::to_string(f.c1_mm) + " mm)";
    return res;
  }
  if (!(f.c2_mm > 0.0)) {
    res.error = "fit implies a non-positive deceleration (c2 = " + std::to_string(f.c2_mm) + " mm)";
    return res;
  }
  f.k_beam = student_t_quantile(opt.confidence, f.beam_runs - 3.0);
  const double v = f.v100_mm_s;
  f.t_r_s = f.c1_mm / v;
  f.t_r_ci_s = (f.c1_mm + f.k_beam * f.se_c1_mm) / v - f.t_r_s;
  f.a_mm_s2 = v * v / (2.0 * f.c2_mm);
  f.a_ci_mm_s2 = v * v / (2.0 * (f.c2_mm + f.k_beam * f.se_c2_mm)) - f.a_mm_s2;

  // Detection time: the sensor chain stops later along the travel by e0 + t_d v.
  Eigen::MatrixXd xd(paired.size(), 2);
  Eigen::VectorXd yd(paired.size());
  for (std::size_t k = 0; k < paired.size(); ++k) {
    xd.row(k) << 1.0, paired[k]->speed_mm_s;
    yd(k) = f.travel_sign * (*paired[k]->sensor_stop_mm - *paired[k]->beam_stop_mm);
  }
  const auto qd = least_squares(xd, yd);
  if (!qd) {
    res.error = "detection-time fit is degenerate (need at least 2 distinct speeds)";
    return res;
  }
  f.e0_mm = qd->beta(0);
  f.t_d_s = qd->beta(1);
  f.se_t_d_s = std::sqrt(qd->cov(1, 1));
  // Differences that do not grow with speed (as in real testbed data) say
  // nothing about t_d beyond an upper bound; the beam fit above stands.
  f.t_d_identifiable = f.t_d_s >= 0.0;
  f.k_pair = student_t_quantile(opt.confidence, f.paired_runs - 2.0);
  f.t_d_ci_s = f.k_pair * f.se_t_d_s;
  res.fit = f;
  return res;
}

}  // namespace ssm::core::evaluation
