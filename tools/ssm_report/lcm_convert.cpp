#include "lcm_convert.hpp"

#include <cmath>
#include <limits>

namespace ssm::tools {

std::optional<core::TruthSample> to_truth_sample(const ssm::ground_truth_t& m) {
  core::TruthSample s;
  s.utime = m.utime;
  s.tcp = {m.tcp_x_m, m.tcp_y_m};
  s.tcp_z_m = std::isfinite(m.tcp_z_m) ? m.tcp_z_m : 0.0;
  s.tcp_speed_m_s = std::isfinite(m.tcp_speed_m_s) ? m.tcp_speed_m_s
                                                   : std::hypot(m.tcp_vx_m_s, m.tcp_vy_m_s);
  s.contact_threshold_m = m.contact_threshold_m;
  s.contact = m.contact != 0;
  if (!std::isfinite(s.tcp.x_m) || !std::isfinite(s.tcp.y_m) || !std::isfinite(s.tcp_speed_m_s) ||
      !std::isfinite(s.contact_threshold_m))
    return std::nullopt;
  if (m.min_distance_m >= 0.0 && std::isfinite(m.min_distance_m)) {
    s.distance_m = m.min_distance_m;
  } else {
    for (const auto& h : m.humans) {
      const double d = core::distance(s.tcp, {h.x_m, h.y_m});
      if (std::isfinite(d) && (!s.distance_m || d < *s.distance_m)) s.distance_m = d;
    }
  }
  return s;
}

core::ThresholdSample to_threshold_sample(const ssm::ssm_status_t& m) {
  core::ThresholdSample t;
  t.utime = m.utime;
  const auto n = static_cast<int>(m.pairs.size());
  int k = m.decisive_pair;
  if (k < 0 || k >= n) {
    k = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const double margin = m.pairs[static_cast<std::size_t>(i)].distance_m -
                            m.pairs[static_cast<std::size_t>(i)].separation_m;
      if (margin < best) best = margin, k = i;
    }
  }
  if (k >= 0 && std::isfinite(m.pairs[static_cast<std::size_t>(k)].separation_m))
    t.pause_threshold_m = m.pairs[static_cast<std::size_t>(k)].separation_m;
  return t;
}

std::optional<core::CommandSample> to_command_sample(const ssm::ssm_command_t& m) {
  switch (m.op) {
    case ssm::ssm_command_t::OP_RESUME: return core::CommandSample{m.utime, core::CommandOp::resume};
    case ssm::ssm_command_t::OP_SLOW: return core::CommandSample{m.utime, core::CommandOp::slow};
    case ssm::ssm_command_t::OP_STOP: return core::CommandSample{m.utime, core::CommandOp::stop};
    default: return std::nullopt;
  }
}

}  // namespace ssm::tools
