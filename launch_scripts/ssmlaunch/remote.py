"""Reaching a process's host: local, `netns NAME` (ip netns exec) or `ssh USER@HOST`.

Pid files and logs live on the process's host, so everything about a process is
done there by a host-side op of this same script (`ssm_launch _OP SPEC-JSON`),
which prints its answer on stdout. On the local host the op runs in-process.
"""
import contextlib
import io
import json
import os
import shlex
import subprocess

from . import SCRIPT
from .config import host_value, proc_payload
from .state import host_status
from .supervise import op_signal, op_start, op_supervise
from .waits import op_wait

HOST_OPS = {"_supervise": op_supervise, "_signal": op_signal, "_start": op_start, "_wait": op_wait,
            "_status": lambda spec: print(json.dumps(host_status(spec))) or 0}


def transport_prefix(host):
    if host["kind"] == "netns":
        return ["ip", "netns", "exec", host["netns"]]
    if host["kind"] == "ssh":
        # BatchMode: fail instead of prompting for a password in the middle of a start.
        return ["ssh", "-o", "BatchMode=yes", host["target"]]
    return []


def on_host(host, argv, **kw):
    """Runs argv on the host (ssh: as one quoted shell command)."""
    if host["kind"] == "ssh":
        return subprocess.run(transport_prefix(host) + [shlex.join(argv)], **kw)
    return subprocess.run(transport_prefix(host) + argv, **kw)


def env_argv(env, argv):
    """argv run with env added, in a form that survives every transport."""
    return ["env"] + [f"{k}={v}" for k, v in env.items()] + argv


def run_host_op(cfg, p, op):
    """(exit code, output) of host op `_OP` for process p, on p's host."""
    host = cfg["hosts"][p["host"]]
    spec = proc_payload(cfg, p)
    if host["kind"] == "local":
        # Same machine, same namespaces: no subprocess needed (_start detaches its own).
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            rc = HOST_OPS["_" + op](spec)
        return rc, buf.getvalue().strip()
    # Over ssh the script is the one in that host's checkout.
    script = SCRIPT if host["kind"] != "ssh" else os.path.join(host_value(cfg, host, "root"),
                                                               "launch_scripts", "ssm_launch")
    r = on_host(host, ["python3", script, "_" + op, json.dumps(spec)], capture_output=True, text=True)
    return r.returncode, (r.stdout + r.stderr).strip()


def status_of(cfg, p):
    """The `_status` answer for p; 'unknown (...)' when the host did not give one."""
    rc, out = run_host_op(cfg, p, "status")
    try:
        return json.loads(out.splitlines()[-1])
    except (ValueError, IndexError):
        return {"name": p["name"], "state": f"unknown ({out or 'no answer'})", "running": False}
