#include "ssm/common/process_memory.hpp"

#include <malloc.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace ssm::common {

bool running_realtime() {
  const int policy = ::sched_getscheduler(0);
  return policy == SCHED_FIFO || policy == SCHED_RR;
}

ProcessMemory prepare_process_memory(bool lock) {
  ProcessMemory m;
  // mallopt returns 1 on success. A trim threshold of the largest value: never
  // trim; no mmap'd blocks: large ones come from the (kept) heap as well.
  m.heap_kept = ::mallopt(M_TRIM_THRESHOLD, -1) == 1 && ::mallopt(M_MMAP_MAX, 0) == 1;
  if (lock) {
    // MCL_ONFAULT: pages are locked as they are first touched, so that thread
    // stacks and LCM's buffers are not all populated up front.
    if (::mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) == 0)
      m.locked = true;
    else
      m.lock_error = std::string("mlockall: ") + std::strerror(errno);
  }
  return m;
}

void prepare_process_memory_logged(const std::string& process_name) {
  const bool rt = running_realtime();
  const ProcessMemory m = prepare_process_memory(rt);
  if (rt && !m.locked)
    spdlog::warn("{}: real-time, but memory not locked ({}); heap {}", process_name, m.lock_error,
                 m.heap_kept ? "kept" : "not kept");
  else
    spdlog::info("{}: heap {}{}", process_name, m.heap_kept ? "kept (no trimming, no mmap'd blocks)" : "NOT kept",
                 m.locked ? ", memory locked (real-time)" : "");
}

}  // namespace ssm::common
