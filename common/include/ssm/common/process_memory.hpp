#pragma once
// Memory settings for a process on the safety path, applied once at start.
//
// glibc hands freed memory at the top of the heap back to the kernel (brk)
// and serves large blocks with mmap/munmap. A loop that allocates and frees
// the same buffers for every message then page-faults them in again each
// time: the scanner driver spent about three quarters of its CPU in page
// faults and heap trimming, ~0.15 ms per telegram on the CI VM (perf). With
// the heap kept (no trimming, large blocks from the heap too) the loop's
// memory stops faulting once it has reached its peak. A process that runs
// real-time (SCHED_FIFO or SCHED_RR, e.g. an ssm_launch rt_priority) also
// locks its memory (mlockall, pages locked as they are touched), so that
// nothing it uses is paged out under it.
#include <string>

namespace ssm::common {

struct ProcessMemory {
  bool heap_kept = false;   // mallopt accepted
  bool locked = false;      // mlockall done
  std::string lock_error;   // why locking failed, when it was asked for
};

// True when the calling thread runs under SCHED_FIFO or SCHED_RR.
bool running_realtime();

// Keeps the heap; locks memory when `lock`. Never throws: a failure to lock
// (no privilege, RLIMIT_MEMLOCK) is reported, and the process runs on.
ProcessMemory prepare_process_memory(bool lock);

// prepare_process_memory(running_realtime()), with one log line saying what
// was done (a warning when locking failed).
void prepare_process_memory_logged(const std::string& process_name);

}  // namespace ssm::common
