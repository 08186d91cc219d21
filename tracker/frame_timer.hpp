#pragma once
// CPU time spent on one frame, for track_list_t.processing_time_us. CPU time of
// the calling thread: comparable between implementations on a shared machine,
// unlike wall time. Disabled, it reads no clock (a system call per read) and
// every elapsed time is 0, so that offline re-tracking can write byte-identical
// output (ssm_retrack --zero-processing-time).
#include <cstdint>

namespace ssm::tracker {

class FrameTimer {
 public:
  // Starts timing the frame now (reads the clock only when enabled).
  explicit FrameTimer(bool enabled);
  // CPU µs of this thread since the start; 0 when disabled.
  std::int64_t elapsed_us() const;

 private:
  bool enabled_;
  std::int64_t start_us_ = 0;
};

}  // namespace ssm::tracker
