#pragma once
// When the simulator's loop sleeps and when it waits by polling the clock.
//
// A timer wake-up of a sleeping CPU is late: on the 2-core CI VM by 0.14 ms at
// p50 and 0.44 ms at p99 (up to ms), measured with a SCHED_FIFO ppoll sleeper.
// A scanner's hardware sends its telegram on time, so a telegram that left
// late would add the simulator's wake-up to what bench/e2e reports as driver
// latency. With a spin time the loop sleeps until that long before the next
// telegram and waits the rest by reading the clock: the telegram leaves within
// microseconds of its time. Only telegrams get this; other events (robot STATE
// lines, ground truth) sleep as before.
#include <algorithm>

namespace ssm::sim {

struct WakePlan {
  double sleep_until_s;   // ppoll until here (fds may wake it earlier)
  double spin_until_s;    // then poll the clock until here; <= sleep_until_s: no spin
};

// next_event_s: the earliest event of any kind; next_send_s: the earliest
// telegram's send time (+inf when none is pending); spin_s >= 0.
inline WakePlan plan_wake(double next_event_s, double next_send_s, double spin_s) {
  if (spin_s <= 0.0 || next_send_s > next_event_s) return {next_event_s, next_event_s};
  return {next_send_s - spin_s, next_send_s};
}

}  // namespace ssm::sim
