#pragma once
// The few ROS 1 messages ssm_import reads, deserialized by their known layout
// (little endian; strings and variable arrays are uint32 length + elements;
// time is uint32 sec + uint32 nsec). Each decode reads exactly the message's
// bytes and throws RosDecodeError (with the byte offset in the message) when
// they are short or, for fixed-size messages, too long.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssm::tools::rosbag {

class RosDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Known layouts by type name and md5sum (a type whose md5sum differs has
// another layout and is not decoded).
inline constexpr char kLaserScanType[] = "sensor_msgs/LaserScan";
inline constexpr char kLaserScanMd5[] = "90c7ef2dc6895d81024acba2ac42f369";
inline constexpr char kOdometryType[] = "nav_msgs/Odometry";
inline constexpr char kOdometryMd5[] = "cd5e73d190d741a2f92e81eda573aca7";
inline constexpr char kTfType[] = "tf2_msgs/TFMessage";   // tf/tfMessage has the same layout and md5sum
inline constexpr char kTfOldType[] = "tf/tfMessage";
inline constexpr char kTfMd5[] = "94810edda583a504dfda3829e70d7eec";
inline constexpr char kPersonType[] = "leg_tracker/Person";            // geometry_msgs/Pose pose, uint32 id
inline constexpr char kPersonArrayType[] = "leg_tracker/PersonArray";  // std_msgs/Header header, Person[] people
inline constexpr char kPoseArrayType[] = "geometry_msgs/PoseArray";    // std_msgs/Header header, Pose[] poses
inline constexpr char kPoseArrayMd5[] = "916c28c5764443f268b296bb671b9d97";

struct RosHeader {
  std::uint32_t seq = 0;
  std::uint32_t stamp_sec = 0, stamp_nsec = 0;
  std::string frame_id;
  std::int64_t stamp_us() const { return std::int64_t{stamp_sec} * 1'000'000 + stamp_nsec / 1000; }
};

struct RosLaserScan {
  RosHeader header;
  float angle_min = 0, angle_max = 0, angle_increment = 0, time_increment = 0, scan_time = 0, range_min = 0,
        range_max = 0;
  std::vector<float> ranges, intensities;
};

struct RosPose {
  double x = 0, y = 0, z = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
  double yaw_rad() const;   // heading about z
};

struct RosPerson {
  RosPose pose;
  std::uint32_t id = 0;
};

struct RosPersonArray {
  RosHeader header;
  std::vector<RosPerson> people;
};

struct RosPoseArray {
  RosHeader header;
  std::vector<RosPose> poses;
};

struct RosOdometry {
  RosHeader header;
  std::string child_frame_id;
  RosPose pose;   // pose.pose; its covariance and the twist are not read
};

struct RosTransform {
  RosHeader header;          // header.frame_id: the parent
  std::string child_frame_id;
  RosPose transform;         // translation as x, y, z; rotation as the quaternion
};

RosLaserScan decode_laser_scan(std::span<const std::uint8_t> b);
RosPerson decode_person(std::span<const std::uint8_t> b);
RosPersonArray decode_person_array(std::span<const std::uint8_t> b);
RosPoseArray decode_pose_array(std::span<const std::uint8_t> b);
RosOdometry decode_odometry(std::span<const std::uint8_t> b);
std::vector<RosTransform> decode_tf(std::span<const std::uint8_t> b);   // TFMessage: TransformStamped[]

}  // namespace ssm::tools::rosbag
