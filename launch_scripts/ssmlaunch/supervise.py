"""The supervisor of one process, on its host, and the order a cell is stopped in.

`_start` detaches a supervisor (`ssm_launch _supervise SPEC`); the supervisor
runs the process, appends its output to NAME.log, restarts it per the respawn
policy and records how it ended, so that `status` can tell "stopped" (we asked)
from "crashed". `_signal` asks a supervisor to stop its process.
"""
import json
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time

from . import SCRIPT
from .config_process import SIGNALS
from .sched import sched_label, set_scheduling
from .state import alive, files, host_status, read_int, unlink, write_state


def resolve_command(spec):
    """A path as given (relative to cwd); a bare name from bin_dir, then PATH."""
    cmd = spec["command"]
    if "/" in cmd:
        return cmd if os.path.isabs(cmd) else os.path.join(spec["cwd"], cmd)
    cand = os.path.join(spec["bin_dir"], cmd)
    if os.path.isfile(cand) and os.access(cand, os.X_OK):
        return cand
    return shutil.which(cmd) or cand


def spawn(argv, env, spec, log, sched):
    """(process, None), or (None, why it could not start).

    The process gets its own process group, so that a stop reaches what it forks.
    """
    rt, cpus = spec.get("rt_priority"), spec.get("cpus")
    try:
        return subprocess.Popen(argv, env=env, cwd=spec["cwd"], stdin=subprocess.DEVNULL, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True,
                                preexec_fn=(lambda: set_scheduling(rt, cpus)) if sched else None), None
    except (OSError, subprocess.SubprocessError) as e:
        if isinstance(e, OSError):
            return None, e.strerror or str(e)
        # preexec_fn failed: the policy or the CPUs could not be set
        return None, "cannot set its scheduling (SCHED_FIFO needs root or CAP_SYS_NICE; CPUs must exist)"


def wait_child(p, spec, stop, log):
    """Its exit code; SIGKILL to its group once a requested stop takes over stop_timeout_s."""
    deadline = None
    while True:
        try:
            return p.wait(timeout=0.2)
        except subprocess.TimeoutExpired:
            if stop["requested"]:
                deadline = deadline or time.time() + spec["stop_timeout_s"]
                if time.time() > deadline:
                    log.write(b"=== ssm_launch: did not stop in time: SIGKILL\n")
                    try:
                        os.killpg(p.pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass


def op_supervise(spec):
    """Host op `_supervise`: runs the process, restarts it per policy, records how it ended."""
    f = files(spec["run_dir"], spec["name"])
    os.makedirs(spec["run_dir"], exist_ok=True)
    argv = [resolve_command(spec)] + spec["args"]
    env = dict(os.environ)
    env["PATH"] = spec["bin_dir"] + os.pathsep + env.get("PATH", "")
    env.update(spec["env"])
    stop = {"requested": False}
    child = {"p": None}

    def on_signal(signum, frame):
        stop["requested"] = True
        p = child["p"]
        if p and p.poll() is None:
            try:
                os.killpg(p.pid, SIGNALS[spec["stop_signal"]])
            except ProcessLookupError:
                pass

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)   # outlives the launcher's terminal or ssh session
    st = {"starts": 0, "crashes": 0, "last_exit": None, "since": None, "stop_requested": False, "ended": None,
          "argv": argv}
    with open(f["pid"], "w") as pf:
        pf.write(str(os.getpid()))
    log = open(f["log"], "ab", buffering=0)
    sched = sched_label(spec.get("rt_priority"), spec.get("cpus"))
    sched = f" ({sched})" if sched else ""
    while not stop["requested"]:
        log.write(f"=== ssm_launch: {time.strftime('%Y-%m-%d %H:%M:%S')} start{sched}: {shlex.join(argv)}\n".encode())
        p, why = spawn(argv, env, spec, log, sched)
        if p is None:
            log.write(f"=== ssm_launch: cannot start {argv[0]}{sched}: {why}\n".encode())
            st.update(last_exit=127, crashes=st["crashes"] + 1, ended=f"failed to start {argv[0]}{sched}: {why}")
            write_state(f["state"], st)
            break
        child["p"] = p
        st["starts"] += 1
        st["since"] = time.time()
        with open(f["child"], "w") as cf:
            cf.write(str(p.pid))
        write_state(f["state"], st)
        rc = wait_child(p, spec, stop, log)
        how = f"signal {-rc}" if rc < 0 else f"exit {rc}"
        log.write(f"=== ssm_launch: {time.strftime('%H:%M:%S')} {spec['name']} ended: {how}\n".encode())
        st["last_exit"] = rc
        st["ended_at"] = time.time()
        if not stop["requested"]:
            if rc != 0:
                st["crashes"] += 1
            st["ended"] = ("exited 0" if rc == 0 else f"crashed ({how})")
            write_state(f["state"], st)
            again = spec["respawn"] == "always" or (spec["respawn"] == "on-failure" and rc != 0)
            if not again or st["starts"] > spec["max_respawns"]:
                break
            t_end = time.time() + spec["respawn_delay_s"]
            while time.time() < t_end and not stop["requested"]:
                time.sleep(0.05)
        if stop["requested"]:   # during the run or the respawn delay
            st.update(stop_requested=True, ended=f"stopped ({how})")
            write_state(f["state"], st)
            break
    unlink(f["pid"], f["child"])
    return 0


def op_signal(spec):
    """Host op `_signal`: asks the supervisor to stop and waits until it is gone.

    Prints 'stopped', 'killed' (it did not go in time) or 'not running'.
    """
    f = files(spec["run_dir"], spec["name"])
    pid = read_int(f["pid"])
    if pid is None or not alive(pid):
        print("not running")
        return 0
    os.kill(pid, signal.SIGTERM)
    deadline = time.time() + spec["stop_timeout_s"] + 3.0
    while alive(pid) and time.time() < deadline:
        time.sleep(0.05)
    if alive(pid):
        child = read_int(f["child"])
        for q in (child, pid):
            if q:
                try:
                    os.killpg(q, signal.SIGKILL) if q == child else os.kill(q, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
        print("killed")
        return 0
    print("stopped")
    return 0


def op_start(spec):
    """Host op `_start`: starts the supervisor detached; returns at once."""
    st = host_status(spec)
    if st["running"]:
        print(f"already running (pid {st['pid']})")
        return 0
    os.makedirs(spec["run_dir"], exist_ok=True)
    f = files(spec["run_dir"], spec["name"])
    unlink(f["state"], f["child"])
    sup = subprocess.Popen([sys.executable, SCRIPT, "_supervise", json.dumps(spec)], stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
                           close_fds=True)
    # The supervisor rewrites this with its own (same) pid; writing it here makes
    # `status` see the process as starting at once, and lets start return without
    # waiting for a second interpreter to come up (the waits of the next process
    # check readiness).
    with open(f["pid"], "w") as pf:
        pf.write(str(sup.pid))
    print(f"starting (supervisor pid {sup.pid})")
    return 0


def stop_order(procs, whole_cell):
    """The order `stop` goes through procs (given in start order).

    For the whole cell the robot side first (a silent bridge makes the controller
    stop on its own), in file order, then every other process in reverse start
    order (the logger, started first, records the stop). Named processes are
    stopped in the order named.
    """
    if not whole_cell:
        return list(procs)
    return [p for p in procs if p["robot"]] + [p for p in reversed(procs) if not p["robot"]]
