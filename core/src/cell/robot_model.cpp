#include "ssm/core/cell/robot_model.hpp"

#include <cmath>
#include <numbers>

#include "ssm/core/base/geometry.hpp"

namespace ssm::core::inline cell {

const RobotPoint* RobotModel::find_point(const std::string& name) const {
  for (const auto& p : points)
    if (p.name == name) return &p;
  return nullptr;
}

Eigen::Isometry3d dh_transform(const DhJoint& j, double q) {
  const double theta = j.theta_rad + (j.type == JointType::kRevolute ? q : 0.0);
  const double d = j.d_m + (j.type == JointType::kPrismatic ? q : 0.0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(j.a_m, 0.0, d));  // Tz(d) then Tx(a): both in the rotated frame
  t.rotate(Eigen::AngleAxisd(j.alpha_rad, Eigen::Vector3d::UnitX()));
  return t;
}

std::vector<Eigen::Isometry3d> forward_frames(const RobotModel& model, const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(model.joints.size() + 1);
  frames.push_back(model.base);
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const double qi = i < static_cast<std::size_t>(q.size()) ? q[static_cast<Eigen::Index>(i)] : 0.0;
    frames.push_back(frames.back() * dh_transform(model.joints[i], qi));
  }
  return frames;
}

Eigen::Vector3d point_position(const std::vector<Eigen::Isometry3d>& frames, const RobotPoint& p) {
  return frames.at(static_cast<std::size_t>(p.frame)) * p.offset_m;
}

Eigen::Vector3d tcp_position(const RobotModel& model, const Eigen::VectorXd& q) {
  return point_position(forward_frames(model, q), model.tcp);
}

std::vector<NamedPosition> point_positions(const RobotModel& model, const Eigen::VectorXd& q) {
  const auto frames = forward_frames(model, q);
  std::vector<NamedPosition> out;
  out.reserve(model.points.size());
  for (const auto& p : model.points) out.push_back({p.name, point_position(frames, p), p.radius_m});
  return out;
}

Eigen::Matrix3Xd translational_jacobian(const RobotModel& model, const Eigen::VectorXd& q,
                                        const RobotPoint& p) {
  const auto frames = forward_frames(model, q);
  const Eigen::Vector3d x = point_position(frames, p);
  Eigen::Matrix3Xd jac = Eigen::Matrix3Xd::Zero(3, model.dof());
  // Joint i moves frames after it; its axis is z of frame i (before the joint).
  for (int i = 0; i < model.dof() && i < p.frame; ++i) {
    const auto& f = frames[static_cast<std::size_t>(i)];
    const Eigen::Vector3d z = f.linear().col(2);
    if (model.joints[static_cast<std::size_t>(i)].type == JointType::kPrismatic)
      jac.col(i) = z;
    else
      jac.col(i) = z.cross(x - f.translation());
  }
  return jac;
}

std::optional<Eigen::VectorXd> rail_joints_for_tcp_x(const RobotModel& model, double tcp_x_m) {
  if (model.joints.empty() || model.joints[0].type != JointType::kPrismatic) return std::nullopt;
  const Eigen::Vector3d axis = model.base.linear().col(2);
  if (std::abs(axis.x() - 1.0) > 1e-9) return std::nullopt;
  Eigen::VectorXd q = model.home;
  q[0] = 0.0;
  const double x0 = tcp_position(model, q).x();
  q[0] = tcp_x_m - x0;
  if (q[0] < model.joints[0].min - 1e-9 || q[0] > model.joints[0].max + 1e-9) return std::nullopt;
  return q;
}

namespace {

RobotPoint read_point(const config::Reader& r, int dof, bool with_radius) {
  RobotPoint p;
  if (with_radius) {
    r.reject_unknown({"name", "frame", "offset", "radius_m"});
    p.name = r.text("name");
    p.radius_m = r.number("radius_m");
    r.require_positive("radius_m", p.radius_m);
  } else {
    r.reject_unknown({"frame", "offset"});
  }
  const long long frame = r.integer("frame");
  if (frame < 0 || frame > dof) r.problem("frame", "must be in 0.." + std::to_string(dof));
  p.frame = static_cast<int>(frame);
  const auto off = r.numbers("offset");
  if (off.size() == 3)
    p.offset_m = {off[0], off[1], off[2]};
  else if (r.has("offset"))
    r.problem("offset", "must be [x, y, z]");
  return p;
}

}  // namespace

RobotModel read_robot_model(const config::Reader& r) {
  RobotModel m;
  r.reject_unknown({"name", "base", "joints", "home", "tcp", "points"});
  m.name = r.text("name");
  const auto base = r.child("base");
  if (base.valid()) {
    base.reject_unknown({"x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"});
    m.base = Eigen::Isometry3d::Identity();
    m.base.translate(Eigen::Vector3d(base.number("x"), base.number("y"), base.number("z")));
    // Roll-pitch-yaw about fixed x, y, z axes: R = Rz(yaw) Ry(pitch) Rx(roll).
    m.base.rotate(Eigen::AngleAxisd(deg_to_rad(base.number("yaw_deg")), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(deg_to_rad(base.number("pitch_deg")), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(deg_to_rad(base.number("roll_deg")), Eigen::Vector3d::UnitX()));
  }
  for (const auto& j : r.list("joints")) {
    j.reject_unknown({"name", "type", "theta_deg", "d", "a", "alpha_deg", "min", "max", "min_deg", "max_deg"});
    DhJoint dj;
    dj.name = j.text("name");
    const std::string type = j.text("type");
    j.require_one_of("type", type, {"revolute", "prismatic"});
    dj.type = type == "prismatic" ? JointType::kPrismatic : JointType::kRevolute;
    dj.theta_rad = deg_to_rad(j.number("theta_deg"));
    dj.d_m = j.number("d");
    dj.a_m = j.number("a");
    dj.alpha_rad = deg_to_rad(j.number("alpha_deg"));
    if (dj.type == JointType::kPrismatic) {
      dj.min = j.number("min");
      dj.max = j.number("max");
    } else {
      dj.min = deg_to_rad(j.number("min_deg"));
      dj.max = deg_to_rad(j.number("max_deg"));
    }
    if (std::isfinite(dj.min) && std::isfinite(dj.max) && dj.min >= dj.max)
      j.problem("max", "joint limits must satisfy min < max");
    m.joints.push_back(dj);
  }
  const auto home = r.numbers("home");
  if (r.has("home") && home.size() != m.joints.size())
    r.problem("home", "needs one value per joint (" + std::to_string(m.joints.size()) + ")");
  m.home = Eigen::VectorXd::Zero(m.dof());
  for (int i = 0; i < m.dof() && i < static_cast<int>(home.size()); ++i) {
    const auto& j = m.joints[static_cast<std::size_t>(i)];
    m.home[i] = j.type == JointType::kPrismatic ? home[static_cast<std::size_t>(i)]
                                                : deg_to_rad(home[static_cast<std::size_t>(i)]);
    if (m.home[i] < j.min || m.home[i] > j.max)
      r.problem("home[" + std::to_string(i) + "]", "outside the joint limits of '" + j.name + "'");
  }
  const auto tcp = r.child("tcp");
  if (tcp.valid()) m.tcp = read_point(tcp, m.dof(), false);
  m.tcp.name = "tcp";
  for (const auto& p : r.list("points")) m.points.push_back(read_point(p, m.dof(), true));
  for (const char* required : {"tool", "forearm", "elbow", "base"})
    if (r.has("points") && !m.find_point(required))
      r.problem("points", std::string("needs a point named '") + required + "'");
  return m;
}

RobotModel load_robot_model(const std::filesystem::path& file) {
  config::Errors errors;
  const auto root = config::load_yaml_file(file, errors);
  RobotModel m;
  if (root) m = read_robot_model(config::Reader(*root, "", errors));
  if (!errors.empty()) throw config::ConfigError(file.string(), std::move(errors));
  return m;
}

}  // namespace ssm::core::cell
