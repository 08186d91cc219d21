"""ssm_launch as a package; launch_scripts/ssm_launch is its entry point.

  cli             the command line and its subcommands (check, start, stop, status, wait)
  config          the launch YAML: ${VAR} substitution, hosts, every problem by key path
  config_process  one entry of `processes:` (command, waits, respawn, scheduling)
  remote          reaching a process's host (local, netns, ssh); the host-side ops
  supervise       the supervisor of one process: start, watch, respawn; the stop order
  state           the supervisor's files in run_dir and the status read from them
  waits           wait_for conditions (HEALTH, TCP, delay)
  sched           real-time priority and CPU affinity
"""
import os

# Paths from the package's real location: the same whichever cwd or symlink it was run from.
_PACKAGE_DIR = os.path.dirname(os.path.realpath(__file__))
# The entry point is run again on each host for the host-side ops (`ssm_launch _OP JSON`).
SCRIPT = os.path.join(os.path.dirname(_PACKAGE_DIR), "ssm_launch")
PROJECT_ROOT = os.path.dirname(os.path.dirname(_PACKAGE_DIR))
