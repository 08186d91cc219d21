// The ROS message decoders against bytes laid out by hand from the message
// definitions (little endian; uint32 lengths before strings and arrays).
#include "ros_msgs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bag_builder.hpp"

namespace ssm::tools::rosbag {
namespace {

using test::bag::Bytes;
using test::bag::put;
using test::bag::put32;

// geometry_msgs/PoseArray: Header (seq u32, stamp sec u32 + nsec u32,
// frame_id string), then u32 count and per pose 7 float64 (position x y z,
// orientation x y z w).
Bytes pose_array_bytes() {
  Bytes b;
  put32(b, 42);           // seq
  put32(b, 1'600'000'000);  // stamp sec
  put32(b, 250'000'000);    // stamp nsec
  put32(b, 5);
  for (char ch : std::string("laser")) b.push_back(static_cast<std::uint8_t>(ch));   // bytes 16..20
  put32(b, 2);            // byte 21: two poses, from byte 25, 56 bytes each
  for (double v : {1.5, -0.25, 0.0, 0.0, 0.0, 0.0, 1.0}) put(b, v);
  for (double v : {2.0, 0.75, 0.1, 0.0, 0.0, 0.7071067811865476, 0.7071067811865476}) put(b, v);
  return b;   // 137 bytes
}

TEST(RosMsgs, PoseArrayDecodesFieldByField) {
  const auto b = pose_array_bytes();
  ASSERT_EQ(b.size(), 137u);
  const auto a = decode_pose_array(b);
  EXPECT_EQ(a.header.seq, 42u);
  EXPECT_EQ(a.header.stamp_sec, 1'600'000'000u);
  EXPECT_EQ(a.header.stamp_nsec, 250'000'000u);
  EXPECT_EQ(a.header.frame_id, "laser");
  ASSERT_EQ(a.poses.size(), 2u);
  EXPECT_EQ(a.poses[0].x, 1.5);
  EXPECT_EQ(a.poses[0].y, -0.25);
  EXPECT_EQ(a.poses[0].qw, 1.0);
  EXPECT_EQ(a.poses[1].x, 2.0);
  EXPECT_EQ(a.poses[1].y, 0.75);
  EXPECT_EQ(a.poses[1].z, 0.1);
  EXPECT_NEAR(a.poses[1].yaw_rad(), std::acos(0.0), 1e-12);
}

TEST(RosMsgs, AnEmptyPoseArrayIsHeaderAndZeroCount) {
  auto b = pose_array_bytes();
  b.resize(21);
  put32(b, 0);
  const auto a = decode_pose_array(b);
  EXPECT_EQ(a.header.frame_id, "laser");
  EXPECT_TRUE(a.poses.empty());
}

TEST(RosMsgs, AShortOrTooLongPoseArrayIsRefusedWithTheOffset) {
  const auto full = pose_array_bytes();
  const auto what = [](const Bytes& b) {
    try {
      decode_pose_array(b);
    } catch (const RosDecodeError& e) {
      return std::string(e.what());
    }
    return std::string("decoded");
  };
  // One byte short: the count promises 112 bytes of poses at byte 25, 111 are there.
  EXPECT_EQ(what(Bytes(full.begin(), full.end() - 1)),
            "message cut off in poses at byte 25 (112 bytes needed, 111 left)");
  // Cut inside the header's frame_id (5 bytes promised at byte 16, 2 left).
  EXPECT_EQ(what(Bytes(full.begin(), full.begin() + 18)),
            "message cut off in header.frame_id at byte 16 (5 bytes needed, 2 left)");
  EXPECT_EQ(what(Bytes(full.begin(), full.begin() + 3)), "message cut off in a field at byte 0 (4 bytes needed, 3 left)");
  auto longer = full;
  longer.push_back(0);
  EXPECT_EQ(what(longer), "geometry_msgs/PoseArray: 1 bytes after the message (byte 137)");
}

}  // namespace
}  // namespace ssm::tools::rosbag
