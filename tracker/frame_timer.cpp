#include "frame_timer.hpp"

#include <ctime>

namespace ssm::tracker {

namespace {

std::int64_t thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

}  // namespace

FrameTimer::FrameTimer(bool enabled) : enabled_(enabled), start_us_(enabled ? thread_cpu_us() : 0) {}

std::int64_t FrameTimer::elapsed_us() const { return enabled_ ? thread_cpu_us() - start_us_ : 0; }

}  // namespace ssm::tracker
