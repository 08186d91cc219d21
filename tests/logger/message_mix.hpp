#pragma once
// The deterministic mix of every ssm message type at its nominal rate (two
// 1081-beam scanners at 200 Hz, robot at 500 Hz, ...): shared by the stress
// publisher (integration test, demo) and the logger benchmarks.
#include <cstdint>
#include <string>
#include <vector>

#include "test_messages.hpp"
#include "test_util.hpp"

namespace ssm::testing {

struct Stream {
  const char* channel;
  double rate_hz;
  int kind;  // which make_* builds its messages
};

inline std::vector<Stream> message_streams(bool scans_only) {
  std::vector<Stream> s = {{"SCAN_A", 200, 0}, {"SCAN_B", 200, 0}};
  if (!scans_only) {
    const std::vector<Stream> more = {{"TRACKS", 200, 1},        {"OCCLUSION", 50, 2},   {"ROBOT_STATE", 500, 3},
                                      {"ROBOT_CIRCLES", 500, 4}, {"SSM_COMMAND", 20, 5}, {"SSM_STATUS", 200, 6},
                                      {"GROUND_TRUTH", 100, 7},  {"HEALTH_SIM", 10, 8}};
    s.insert(s.end(), more.begin(), more.end());
  }
  return s;
}

// The encoded message number `seq` of a stream, stamped `utime`.
inline std::vector<uint8_t> make_payload(const Stream& st, int64_t utime, int32_t seq) {
  switch (st.kind) {
    case 0: return encode(make_scan(utime, seq, st.channel + 5));  // "SCAN_A" -> id "A"
    case 1: return encode(make_track_list(utime, seq));
    case 2: return encode(make_occlusion(utime));
    case 3: return encode(make_robot_state(utime, seq));
    case 4: return encode(make_robot_circles(utime));
    case 5: return encode(make_command(utime, seq));
    case 6: return encode(make_status(utime));
    case 7: return encode(make_ground_truth(utime));
    default: return encode(make_health(utime));
  }
}

// Merges the streams in time order: next() gives the stream whose next
// sample is earliest, its time (s from the start) and its sequence number.
class MessageSchedule {
 public:
  explicit MessageSchedule(std::vector<Stream> streams) : streams_(std::move(streams)), sent_(streams_.size(), 0) {}
  struct Next {
    std::size_t stream;
    double t_s;
    int32_t seq;
  };
  Next next() {
    std::size_t k = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < streams_.size(); ++i) {
      const double t = static_cast<double>(sent_[i]) / streams_[i].rate_hz;
      if (t < best) { best = t; k = i; }
    }
    return {k, best, static_cast<int32_t>(sent_[k]++)};
  }
  const std::vector<Stream>& streams() const { return streams_; }
  const std::vector<long>& sent() const { return sent_; }

 private:
  std::vector<Stream> streams_;
  std::vector<long> sent_;
};

}  // namespace ssm::testing
