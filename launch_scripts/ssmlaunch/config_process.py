"""One entry of the launch file's `processes:` list, validated.

Problems are appended to a list with their key path (processes[I].KEY until the
name is known, processes.NAME.KEY after), never raised: the loader reports all.
"""
import os
import re
import shlex
import signal

RESPAWN = ("never", "on-failure", "always")
SIGNALS = {"INT": signal.SIGINT, "TERM": signal.SIGTERM, "KILL": signal.SIGKILL, "HUP": signal.SIGHUP}
PROCESS_KEYS = {"name", "host", "command", "args", "env", "respawn", "respawn_delay_s", "max_respawns",
                "wait_for", "stop_signal", "stop_timeout_s", "health_name", "robot", "cwd", "rt_priority",
                "cpus"}
WAIT_KINDS = ("health", "tcp", "delay_s")
WAIT_KEYS = ("health", "instance", "tcp", "delay_s", "timeout_s")
NUMBER_DEFAULTS = (("respawn_delay_s", 1.0), ("stop_timeout_s", 5.0), ("max_respawns", 10))


def parse_cpus(value, where, problems):
    """CPU list like taskset's: 0, [0, 1] or "0-1,3" -> sorted list of CPU numbers."""
    items = value if isinstance(value, list) else str(value).split(",")
    cpus = set()
    try:
        for it in items:
            a, _, b = str(it).strip().partition("-")
            lo, hi = int(a), int(b) if b else int(a)
            if lo < 0 or hi < lo:
                raise ValueError
            cpus.update(range(lo, hi + 1))
    except ValueError:
        problems.append(f"{where}: '{value}' is not a CPU list (e.g. 0, [0, 1] or \"0-1,3\")")
        return None
    if not cpus:
        problems.append(f"{where}: empty CPU list")
        return None
    return sorted(cpus)


def env_map(env, where, S, problems):
    """An env: map -> {name: substituted value}; anything else is a problem."""
    if env is None:
        return {}
    if not isinstance(env, dict):
        problems.append(f"{where}: must be a map of NAME: value")
        return {}
    return {str(k): str(S(str(v), f"{where}.{k}")) for k, v in env.items()}


def parse_wait(item, where, problems):
    """One wait_for entry -> {kind, timeout_s, ...}, or None (problem recorded)."""
    if not isinstance(item, dict):
        problems.append(f"{where}: must be a map with one of {', '.join(WAIT_KINDS)}")
        return None
    w = dict(item)
    kinds = [k for k in WAIT_KINDS if k in w]
    if len(kinds) != 1:
        problems.append(f"{where}: needs exactly one of {', '.join(WAIT_KINDS)}")
        return None
    for k in w:
        if k not in WAIT_KEYS:
            problems.append(f"{where}.{k}: unknown key")
    try:
        timeout_s = float(w.get("timeout_s", 20.0))
    except (TypeError, ValueError):
        problems.append(f"{where}.timeout_s: not a number")
        return None
    out = {"kind": kinds[0], "timeout_s": timeout_s}
    if kinds[0] == "health":
        out["health"] = str(w["health"])
        if "instance" in w:
            out["instance"] = str(w["instance"])
    elif kinds[0] == "tcp":
        m = re.fullmatch(r"(.+):(\d+)", str(w["tcp"]))
        if not m:
            problems.append(f"{where}.tcp: '{w['tcp']}' is not HOST:PORT")
            return None
        out["tcp_host"], out["tcp_port"] = m.group(1), int(m.group(2))
    else:
        try:
            out["delay_s"] = float(w["delay_s"])
        except (TypeError, ValueError):
            problems.append(f"{where}.delay_s: not a number")
            return None
    return out


def parse_rt_priority(rt, where, problems):
    try:
        rt = int(str(rt))
        if not 0 <= rt <= 99:
            raise ValueError
        return rt
    except ValueError:
        problems.append(f"{where}: '{rt}' is not 0 (normal scheduling) or a SCHED_FIFO priority 1-99")
        return None


def parse_process(i, p, hosts, names, S, problems):
    """processes[i] -> process dict, or None when it has no usable name (or is no map).

    names: the names seen so far (for duplicates); S(value, where) substitutes
    variables and records unknown ones.
    """
    where = f"processes[{i}]"
    if not isinstance(p, dict):
        problems.append(f"{where}: must be a map")
        return None
    for k in p:
        if k not in PROCESS_KEYS:
            problems.append(f"{where}.{k}: unknown key ({', '.join(sorted(PROCESS_KEYS))})")
    name = p.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name or ""):
        problems.append(f"{where}.name: required, letters, digits, _ . -")
        return None
    where = f"processes.{name}"
    if name in names:
        problems.append(f"{where}: duplicate name")
    names.add(name)
    host = str(p.get("host", "local"))
    if host not in hosts:
        problems.append(f"{where}.host: '{host}' is not in hosts")
    cmd = p.get("command")
    if not isinstance(cmd, str) or not cmd:
        problems.append(f"{where}.command: required")
        cmd = ""
    args = p.get("args") or []
    if isinstance(args, str):
        args = shlex.split(args)
    if not isinstance(args, list):
        problems.append(f"{where}.args: must be a list or a string")
        args = []
    respawn = str(p.get("respawn", "never"))
    if respawn not in RESPAWN:
        problems.append(f"{where}.respawn: '{respawn}' is not one of {', '.join(RESPAWN)}")
    stop_signal = str(p.get("stop_signal", "INT")).upper().replace("SIG", "")
    if stop_signal not in SIGNALS:
        problems.append(f"{where}.stop_signal: '{stop_signal}' is not one of {', '.join(SIGNALS)}")
    wf = p.get("wait_for") or []
    if not isinstance(wf, list):
        problems.append(f"{where}.wait_for: must be a list")
        wf = []
    waits = [w for w in (parse_wait(w, f"{where}.wait_for[{j}]", problems) for j, w in enumerate(wf)) if w]
    try:
        numbers = {k: float(p.get(k, d)) for k, d in NUMBER_DEFAULTS}
    except (TypeError, ValueError):
        problems.append(f"{where}: respawn_delay_s, stop_timeout_s and max_respawns must be numbers")
        numbers = dict(NUMBER_DEFAULTS)
    rt = p.get("rt_priority")
    if rt is not None:
        rt = parse_rt_priority(S(rt, f"{where}.rt_priority"), f"{where}.rt_priority", problems)
    cpus = p.get("cpus")
    if cpus is not None:
        cpus = parse_cpus(S(cpus, f"{where}.cpus"), f"{where}.cpus", problems)
    cmd = S(cmd, f"{where}.command")
    return {
        "name": name, "host": host, "command": cmd,
        "args": [str(S(str(a), f"{where}.args")) for a in args],
        "env": env_map(p.get("env"), f"{where}.env", S, problems),
        "respawn": respawn, "respawn_delay_s": numbers["respawn_delay_s"],
        "max_respawns": int(numbers["max_respawns"]), "wait_for": waits,
        "stop_signal": stop_signal, "stop_timeout_s": numbers["stop_timeout_s"],
        "health_name": str(p.get("health_name", os.path.basename(cmd))),
        "robot": bool(p.get("robot", os.path.basename(cmd) == "robot_bridge")),
        "cwd": S(p.get("cwd"), f"{where}.cwd") if p.get("cwd") else None,
        "rt_priority": rt, "cpus": cpus,
    }
