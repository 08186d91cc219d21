"""wait_for conditions, checked on the waiting process's host (where its LCM
traffic and TCP peers must be reachable from)."""
import os
import shutil
import socket
import subprocess
import time


def check_wait(w, spec, deadline):
    """Blocks until the condition holds; returns an error text or None."""
    if w["kind"] == "delay_s":
        time.sleep(w["delay_s"])
        return None
    if w["kind"] == "tcp":
        while time.time() < deadline:
            try:
                with socket.create_connection((w["tcp_host"], w["tcp_port"]), timeout=0.5):
                    return None
            except OSError:
                time.sleep(0.1)
        return f"nothing listens on {w['tcp_host']}:{w['tcp_port']}"
    tool = os.path.join(spec["bin_dir"], "ssm_health_wait")
    if not os.access(tool, os.X_OK):
        tool = shutil.which("ssm_health_wait") or tool
    argv = [tool, "--process", w["health"], "--timeout-s", f"{max(0.1, deadline - time.time()):.2f}",
            "--log-level", "error"]
    if "instance" in w:
        argv += ["--instance", w["instance"]]
    env = dict(os.environ)
    env.update(spec["env"])
    try:
        r = subprocess.run(argv, env=env)
    except OSError as e:
        return f"cannot run {tool}: {e.strerror}"
    return None if r.returncode == 0 else f"no HEALTH from {w['health']}"


def op_wait(spec):
    """Host op `_wait`: every wait_for in order; exit 1 with the first that failed."""
    for w in spec["wait_for"]:
        err = check_wait(w, spec, time.time() + w["timeout_s"])
        if err:
            print(err)
            return 1
    return 0
