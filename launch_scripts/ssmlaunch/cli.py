"""ssm_launch: start, stop, restart and report the processes of an SSM cell
from a launch configuration (YAML). See launch_scripts/README.md.

  ssm_launch -c CELL.yaml [--set KEY=VALUE ...] check
  ssm_launch -c CELL.yaml start   [PROC ...]
  ssm_launch -c CELL.yaml stop    [PROC ...]     # whole cell: the robot first
  ssm_launch -c CELL.yaml restart [PROC ...]
  ssm_launch -c CELL.yaml status  [PROC ...] [--json] [--health]
  ssm_launch -c CELL.yaml wait    PROC [--timeout-s T]   # until PROC exits; its exit code

Each process runs under a small supervisor (this script, `_supervise`) on its
host; the supervisor owns the process's log file, pid files and respawn policy,
and records how the process ended (so that `status` can tell "stopped" from
"crashed").
"""
import argparse
import json
import os
import shlex
import sys
import time

from .config import ConfigError, load_config, proc_payload, select
from .remote import HOST_OPS, env_argv, on_host, run_host_op, status_of, transport_prefix
from .sched import sched_label
from .supervise import stop_order


def wait_label(w):
    return w.get("health") or (f"{w.get('tcp_host')}:{w.get('tcp_port')}" if w["kind"] == "tcp"
                               else f"{w.get('delay_s')} s")


def cmd_start(cfg, names):
    """In file (or given) order; a process whose waits fail is not started, the rest are."""
    failed = 0
    for p in select(cfg, names):
        st = status_of(cfg, p)
        if st.get("running"):
            print(f"{p['name']:<16} already running (pid {st.get('pid')})")
            continue
        if p["wait_for"]:
            print(f"{p['name']:<16} waiting for {', '.join(wait_label(w) for w in p['wait_for'])}", flush=True)
            rc, out = run_host_op(cfg, p, "wait")
            if rc != 0:
                print(f"{p['name']:<16} NOT started: {out}", flush=True)
                failed += 1
                continue
        rc, out = run_host_op(cfg, p, "start")
        print(f"{p['name']:<16} {out} on {p['host']}, log {proc_payload(cfg, p)['run_dir']}/{p['name']}.log",
              flush=True)
        if rc != 0 or "crashed" in out or "failed" in out:
            failed += 1
    return 1 if failed else 0


def robot_stop(cfg):
    """Publishes a STOP before anything is stopped (anyone may stop the robot)."""
    robots = [p for p in cfg["processes"] if p["robot"]]
    if not robots and cfg["robot_stop"] is None:
        return
    p = robots[0] if robots else cfg["processes"][0]
    host = cfg["hosts"][p["host"]]
    spec = proc_payload(cfg, p)
    argv = cfg["robot_stop"]
    if argv is None:
        tool = os.path.join(spec["bin_dir"], "robot_bridge_sendcmd")
        if host["kind"] != "ssh" and not os.access(tool, os.X_OK):
            print("robot stop: robot_bridge_sendcmd not found; stopping the bridge first instead", flush=True)
            return
        argv = [tool, "--op", "stop", "--reason", "ssm_launch stop", "--rate-hz", "20", "--duration-s", "0.3"]
    r = on_host(host, env_argv(spec["env"], argv), capture_output=True, text=True, timeout=10)
    print(f"robot stop: {'STOP published' if r.returncode == 0 else 'FAILED: ' + (r.stderr or r.stdout).strip()}",
          flush=True)


def cmd_stop(cfg, names):
    procs = select(cfg, names)
    if not names:
        robot_stop(cfg)
    for p in stop_order(procs, whole_cell=not names):
        rc, out = run_host_op(cfg, p, "signal")
        st = status_of(cfg, p)
        print(f"{p['name']:<16} {out}: {st.get('state')}", flush=True)
    return 0


def cmd_status(cfg, names, as_json, health):
    """Exit 0 when every selected process runs, 3 otherwise."""
    procs = select(cfg, names)
    rows = [status_of(cfg, p) for p in procs]
    for r, p in zip(rows, procs):
        r["host"] = p["host"]
    if as_json:
        print(json.dumps(rows, indent=1))
    else:
        print(f"{'process':<16} {'host':<10} {'state':<26} {'pid':>7} {'starts':>6} {'crashes':>7}  log")
        for r in rows:
            print(f"{r['name']:<16} {r['host']:<10} {str(r.get('state')):<26} {str(r.get('pid') or '-'):>7} "
                  f"{str(r.get('starts') or 0):>6} {str(r.get('crashes') or 0):>7}  {r.get('log', '')}")
    if health:
        seen = set()
        for p in procs:
            key = json.dumps(transport_prefix(cfg["hosts"][p["host"]]))
            if key in seen:  # two names for the same machine: listen once
                continue
            seen.add(key)
            spec = proc_payload(cfg, p)
            argv = [os.path.join(spec["bin_dir"], "ssm_health_wait"), "--list", "--timeout-s", "1.5",
                    "--log-level", "error"]
            r = on_host(cfg["hosts"][p["host"]], env_argv(spec["env"], argv), capture_output=True, text=True)
            print(f"HEALTH heard on {p['host']}:\n{r.stdout.rstrip() or '  (none)'}")
    return 0 if all(r.get("running") for r in rows) else 3


def cmd_wait(cfg, names, timeout_s):
    """PROC's exit code once it has ended (1 for a signal), 124 on timeout."""
    if len(names) != 1:
        raise ConfigError("wait needs exactly one process name")
    p = select(cfg, names)[0]
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        st = status_of(cfg, p)
        if not st.get("running"):
            print(f"{p['name']}: {st.get('state')}")
            last = st.get("last_exit")
            return 0 if last == 0 else (last if isinstance(last, int) and 0 < last < 256 else 1)
        time.sleep(0.1)
    print(f"{p['name']}: still running after {timeout_s} s")
    return 124


def cmd_check(cfg):
    print(f"cell {cfg['name']}: {len(cfg['hosts'])} hosts, {len(cfg['processes'])} processes, run_dir {cfg['run_dir']}")
    for p in cfg["processes"]:
        waits = "; ".join(f"{w['kind']}={w.get('health') or w.get('tcp_port') or w.get('delay_s')}"
                          for w in p["wait_for"])
        print(f"  {p['name']:<16} on {p['host']:<8} {shlex.join([p['command']] + p['args'])}"
              f"  [respawn {p['respawn']}{', robot' if p['robot'] else ''}{', waits ' + waits if waits else ''}"
              f"{', ' + sched if (sched := sched_label(p['rt_priority'], p['cpus'])) else ''}]")
    return 0


def parser():
    ap = argparse.ArgumentParser(prog="ssm_launch", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-c", "--config", required=True, help="launch configuration (YAML)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="value of ${KEY} in the configuration (repeatable)")
    ap.add_argument("command", choices=["check", "start", "stop", "restart", "status", "wait"])
    ap.add_argument("procs", nargs="*", help="process names (default: the whole cell)")
    ap.add_argument("--json", action="store_true", help="status: machine-readable")
    ap.add_argument("--health", action="store_true", help="status: also list the HEALTH heard on each host")
    ap.add_argument("--timeout-s", type=float, default=60.0, help="wait: give up after this long")
    return ap


def main(argv):
    """Exit code: 0 ok, 1 a process did not start, 2 configuration or usage, 3 / 124 see status / wait."""
    if len(argv) >= 2 and argv[0] in HOST_OPS:   # run by ssm_launch itself on a process's host
        return HOST_OPS[argv[0]](json.loads(argv[1]))
    a = parser().parse_args(argv)
    variables = {}
    for kv in a.set:
        if "=" not in kv:
            print(f"ssm_launch: --set {kv}: expected KEY=VALUE", file=sys.stderr)
            return 2
        k, v = kv.split("=", 1)
        variables[k] = v
    try:
        cfg = load_config(a.config, variables)
        if a.command == "check":
            return cmd_check(cfg)
        if a.command == "start":
            return cmd_start(cfg, a.procs)
        if a.command == "stop":
            return cmd_stop(cfg, a.procs)
        if a.command == "restart":
            cmd_stop(cfg, a.procs)
            return cmd_start(cfg, a.procs)
        if a.command == "status":
            return cmd_status(cfg, a.procs, a.json, a.health)
        return cmd_wait(cfg, a.procs, a.timeout_s)
    except ConfigError as e:
        print(f"ssm_launch: {e}", file=sys.stderr)
        return 2
