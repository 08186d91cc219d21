#include "ros_msgs.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace ssm::tools::rosbag {
namespace {

static_assert(std::endian::native == std::endian::little, "ROS serialization is read as host-order little endian");

class Cursor {
 public:
  explicit Cursor(std::span<const std::uint8_t> b) : b_(b) {}
  template <class T>
  T get(const char* what = "a field") {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  std::uint32_t length(std::size_t element_bytes, const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(std::uint64_t{n} * element_bytes, what);
    return n;
  }
  std::string string(const char* what) {
    const auto n = length(1, what);
    std::string s(reinterpret_cast<const char*>(b_.data() + p_), n);
    p_ += n;
    return s;
  }
  std::vector<float> floats(const char* what) {
    std::vector<float> v(length(sizeof(float), what));
    std::memcpy(v.data(), b_.data() + p_, v.size() * sizeof(float));
    p_ += v.size() * sizeof(float);
    return v;
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    p_ += n;
  }
  void expect_end(const char* type) const {
    if (p_ != b_.size())
      throw RosDecodeError(std::string(type) + ": " + std::to_string(b_.size() - p_) + " bytes after the message (byte " +
                           std::to_string(p_) + ")");
  }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (b_.size() - p_ < n)
      throw RosDecodeError(std::string("message cut off in ") + what + " at byte " + std::to_string(p_) + " (" +
                           std::to_string(n) + " bytes needed, " + std::to_string(b_.size() - p_) + " left)");
  }
  std::span<const std::uint8_t> b_;
  std::size_t p_ = 0;
};

RosHeader header(Cursor& c) {
  RosHeader h;
  h.seq = c.get<std::uint32_t>();
  h.stamp_sec = c.get<std::uint32_t>();
  h.stamp_nsec = c.get<std::uint32_t>();
  h.frame_id = c.string("header.frame_id");
  return h;
}

RosPose pose(Cursor& c) {
  RosPose p;
  p.x = c.get<double>();
  p.y = c.get<double>();
  p.z = c.get<double>();
  p.qx = c.get<double>();
  p.qy = c.get<double>();
  p.qz = c.get<double>();
  p.qw = c.get<double>();
  return p;
}

RosPerson person(Cursor& c) {
  RosPerson p;
  p.pose = pose(c);
  p.id = c.get<std::uint32_t>();
  return p;
}

}  // namespace

double RosPose::yaw_rad() const { return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)); }

RosLaserScan decode_laser_scan(std::span<const std::uint8_t> b) {
  Cursor c(b);
  RosLaserScan s;
  s.header = header(c);
  s.angle_min = c.get<float>();
  s.angle_max = c.get<float>();
  s.angle_increment = c.get<float>();
  s.time_increment = c.get<float>();
  s.scan_time = c.get<float>();
  s.range_min = c.get<float>();
  s.range_max = c.get<float>();
  s.ranges = c.floats("ranges");
  s.intensities = c.floats("intensities");
  c.expect_end(kLaserScanType);
  return s;
}

RosPerson decode_person(std::span<const std::uint8_t> b) {
  Cursor c(b);
  auto p = person(c);
  c.expect_end(kPersonType);
  return p;
}

RosPersonArray decode_person_array(std::span<const std::uint8_t> b) {
  Cursor c(b);
  RosPersonArray a;
  a.header = header(c);
  const auto n = c.length(7 * sizeof(double) + sizeof(std::uint32_t), "people");
  a.people.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) a.people.push_back(person(c));
  c.expect_end(kPersonArrayType);
  return a;
}

RosPoseArray decode_pose_array(std::span<const std::uint8_t> b) {
  Cursor c(b);
  RosPoseArray a;
  a.header = header(c);
  const auto n = c.length(7 * sizeof(double), "poses");
  a.poses.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) a.poses.push_back(pose(c));
  c.expect_end(kPoseArrayType);
  return a;
}

RosOdometry decode_odometry(std::span<const std::uint8_t> b) {
  Cursor c(b);
  RosOdometry o;
  o.header = header(c);
  o.child_frame_id = c.string("child_frame_id");
  o.pose = pose(c);
  // pose covariance (36 float64), twist (6 float64) and its covariance (36): present, not used.
  c.skip((36 + 6 + 36) * sizeof(double), "the covariances and twist");
  c.expect_end(kOdometryType);
  return o;
}

std::vector<RosTransform> decode_tf(std::span<const std::uint8_t> b) {
  Cursor c(b);
  std::vector<RosTransform> out(c.length(4 * 4 + 4 + 7 * sizeof(double), "transforms"));
  for (auto& t : out) {
    t.header = header(c);
    t.child_frame_id = c.string("child_frame_id");
    t.transform = pose(c);
  }
  c.expect_end(kTfType);
  return out;
}

}  // namespace ssm::tools::rosbag
