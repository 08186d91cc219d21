#pragma once
// CPU time of the calling thread or of the whole process, in microseconds:
// what a computation cost, comparable on a shared machine (unlike wall time).
// One system call per reading.
#include <time.h>

#include <cstdint>

namespace ssm::common {

inline std::int64_t cpu_time_us(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}
inline std::int64_t thread_cpu_us() { return cpu_time_us(CLOCK_THREAD_CPUTIME_ID); }
inline std::int64_t process_cpu_us() { return cpu_time_us(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace ssm::common
