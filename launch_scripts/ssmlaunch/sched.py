"""Real-time priority and CPU affinity of a supervised process."""
import os


def sched_label(rt_priority, cpus):
    """'SCHED_FIFO 22, CPU 0', 'normal scheduling' or '' (as the launcher runs)."""
    parts = [] if rt_priority is None else (["normal scheduling"] if rt_priority == 0 else [f"SCHED_FIFO {rt_priority}"])
    parts += [] if cpus is None else ["CPU " + ",".join(map(str, cpus))]
    return ", ".join(parts)


def set_scheduling(rt_priority, cpus):
    """In the child before exec, so that every thread it starts inherits them."""
    if cpus is not None:
        os.sched_setaffinity(0, cpus)
    if rt_priority == 0:
        os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    elif rt_priority is not None:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(rt_priority))
