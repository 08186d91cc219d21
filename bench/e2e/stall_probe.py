#!/usr/bin/env python3
"""stall_probe.py OUT [--threshold-ms T]: sleeps 1 ms at a time until SIGTERM/SIGINT
and writes every gap longer than T ms (default 5) as "start_us end_us" (wall clock,
us since the epoch) to OUT. Run under SCHED_FIFO (chrt -f 50), one per CPU
(taskset -c N), beside the pipeline: a gap then means that CPU (here: a virtual
CPU of the VM) did not run at all, not that this process was preempted. e2e_latency --stalls OUT sets apart the samples whose path
overlaps such a gap."""
import signal
import sys
import time

out_path = sys.argv[1]
threshold_s = float(sys.argv[sys.argv.index("--threshold-ms") + 1]) / 1000 if "--threshold-ms" in sys.argv else 0.005
running = True


def stop(*_):
    global running
    running = False


signal.signal(signal.SIGTERM, stop)
signal.signal(signal.SIGINT, stop)
with open(out_path, "w", buffering=1) as out:
    out.write(f"# stall_probe: gaps > {threshold_s * 1000:.1f} ms, start_us end_us\n")
    t = time.time()
    while running:
        time.sleep(0.001)
        n = time.time()
        if n - t > threshold_s:
            out.write(f"{int(t * 1e6)} {int(n * 1e6)}\n")
        t = n
