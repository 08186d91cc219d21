#include "train.hpp"

#include <map>
#include <optional>

#include "bag_reader.hpp"
#include "ros_msgs.hpp"

namespace ssm::tools::train_legs {
namespace {

namespace rb = tools::rosbag;

std::string topics_of_type(const std::map<std::string, std::string>& type_by_topic, const char* type) {
  std::string out;
  for (const auto& [topic, t] : type_by_topic)
    if (t == type) out += (out.empty() ? "" : ", ") + topic;
  return out.empty() ? "none" : out;
}

// A connection must carry the layout we decode: same type and md5sum.
void check_type(const BagTopic& s, const rb::Connection& c, const char* type, const char* md5) {
  if (c.type != type || c.md5sum != md5)
    throw TrainError(s.bag.string() + ": topic " + c.topic + " is " + c.type + " (md5sum " + c.md5sum + "), not " +
                     type + " (" + md5 + ")");
}

class Collector {
 public:
  Collector(const BagTopic& s, bool positive, const CollectParams& p) : p_(p), under_(p.undersample_negative) {
    out_.source = s;
    out_.positive = positive;
  }

  void on_connection(const rb::Connection& c) {
    by_topic_[c.topic] = c.type;
    if (c.topic == out_.source.topic) check_type(out_.source, c, rb::kLaserScanType, rb::kLaserScanMd5);
    if (out_.positive && c.topic == p_.positions_topic) check_type(out_.source, c, rb::kPoseArrayType, rb::kPoseArrayMd5);
  }

  void on_message(const rb::BagMessage& m) {
    const auto& topic = m.connection->topic;
    try {
      if (out_.positive && topic == p_.positions_topic) {
        positions_.clear();
        for (const auto& q : rb::decode_pose_array(m.data).poses) positions_.push_back({q.x, q.y});
        ++out_.position_arrays;
      } else if (topic == out_.source.topic) {
        scan(rb::decode_laser_scan(m.data));
      }
    } catch (const rb::RosDecodeError& e) {
      throw TrainError(out_.source.bag.string() + ": " + topic + " (chunk at byte " + std::to_string(m.chunk_offset) +
                       "): " + e.what());
    }
  }

  BagSamples finish() {
    const auto& s = out_.source;
    if (!by_topic_.contains(s.topic))
      throw TrainError(s.bag.string() + ": no topic " + s.topic + " (LaserScan topics: " +
                       topics_of_type(by_topic_, rb::kLaserScanType) + ")");
    if (out_.positive && !by_topic_.contains(p_.positions_topic))
      throw TrainError(s.bag.string() + ": positive bag without the positions topic " + p_.positions_topic +
                       " (PoseArray topics: " + topics_of_type(by_topic_, rb::kPoseArrayType) + ")");
    if (out_.samples.empty())
      throw TrainError(s.name() + ": no samples (" + std::to_string(out_.scans) + " scans, " +
                       std::to_string(out_.scans_used) + " used, " + std::to_string(out_.clusters) + " clusters" +
                       (out_.positive ? ", none within the match distance of a position)" : ")"));
    return std::move(out_);
  }

 private:
  void scan(const rb::RosLaserScan& s) {
    const long long index = out_.scans++;
    // As the public trainer: a positive scan counts only under an annotation.
    if (out_.positive && positions_.empty()) return;
    ++out_.scans_used;
    out_.positions += static_cast<long long>(positions_.size());
    const ScanGeometry g{s.angle_min, s.angle_increment, s.range_min, s.range_max};
    const auto clusters = segment_scan(g, s.ranges, p_.segment);
    out_.clusters += static_cast<long long>(clusters.size());
    const auto add = [&](const Cluster& c) {
      out_.samples.push_back({core::leg_features(c.points, {0, 0}), index, c.first_beam});
    };
    if (out_.positive) {
      for (auto i : clusters_near(clusters, positions_, p_.match_m)) add(clusters[i]);
      for (const auto& q : positions_)
        out_.positions_matched += !clusters_near(clusters, std::span(&q, 1), p_.match_m).empty();
    } else {
      for (const auto& c : clusters)
        if (under_.keep()) add(c);
    }
  }

  const CollectParams& p_;
  Undersampler under_;
  BagSamples out_;
  std::map<std::string, std::string> by_topic_;   // topic -> type (the reader's connections die with it)
  std::vector<core::Point2> positions_;   // the latest PoseArray's
};

}  // namespace

BagSamples collect_samples(const BagTopic& source, bool positive, const CollectParams& p) {
  Collector col(source, positive, p);
  try {
    rb::BagReader reader(source.bag);
    reader.read({.on_connection = [&](const rb::Connection& c) { col.on_connection(c); },
                 .on_message = [&](const rb::BagMessage& m) { col.on_message(m); },
                 .on_progress = {}});
  } catch (const rb::BagError& e) {
    throw TrainError(std::string(e.what()) + " (reading " + source.topic + ")");
  }
  return col.finish();
}

std::vector<core::LegFeatures> features_of(const std::vector<BagSamples>& bags, bool positive) {
  std::vector<core::LegFeatures> out;
  for (const auto& b : bags)
    if (b.positive == positive)
      for (const auto& s : b.samples) out.push_back(s.features);
  return out;
}

Confusion confusion(const core::LegClassifier& c, const std::vector<BagSamples>& bags) {
  Confusion out;
  for (const auto& b : bags)
    for (const auto& s : b.samples) {
      const bool leg = c.leg_probability(s.features) >= kLegThreshold;
      if (b.positive) {
        ++out.legs;
        out.legs_kept += leg;
      } else {
        ++out.others;
        out.others_rejected += !leg;
      }
    }
  return out;
}

}  // namespace ssm::tools::train_legs
