"""The launch configuration: YAML in, a validated dict out.

Every problem is collected with its key path and reported at once (ConfigError),
so that one run of `check` shows all that is wrong with a file.
"""
import os
import re
import shlex

from . import PROJECT_ROOT
from .config_process import env_map, parse_process

TOP_KEYS = {"name", "root", "bin_dir", "run_dir", "lcm_url", "env", "hosts", "processes", "robot_stop"}
HOST_KEYS = ("root", "bin_dir", "run_dir", "env")


class ConfigError(Exception):
    pass


def subst(value, variables, where, problems):
    """${NAME} from --set variables, then from the environment; unknown -> problem."""
    if not isinstance(value, str):
        return value

    def rep(m):
        k = m.group(1)
        if k in variables:
            return variables[k]
        if k in os.environ:
            return os.environ[k]
        problems.append(f"{where}: unknown variable ${{{k}}} (give --set {k}=...)")
        return m.group(0)
    return re.sub(r"\$\{([A-Za-z_][A-Za-z0-9_]*)\}", rep, value)


def parse_host(name, spec, problems):
    """'local' | 'ssh USER@HOST' | 'netns NAME', or a map with that as `transport`."""
    where = f"hosts.{name}"
    extra = {}
    if isinstance(spec, dict):
        extra = dict(spec)
        spec = extra.pop("transport", None)
    if not isinstance(spec, str) or not spec.split():
        problems.append(f"{where}: must be 'local', 'ssh USER@HOST' or 'netns NAME'")
        return None
    words = spec.split()
    host = {"name": name, "kind": words[0]}
    if words[0] == "local" and len(words) == 1:
        pass
    elif words[0] == "ssh" and len(words) == 2:
        host["target"] = words[1]
    elif words[0] == "netns" and len(words) == 2:
        host["netns"] = words[1]
    else:
        problems.append(f"{where}: '{spec}' is not 'local', 'ssh USER@HOST' or 'netns NAME'")
        return None
    for k in list(extra):
        if k not in HOST_KEYS:
            problems.append(f"{where}.{k}: unknown key ({', '.join(HOST_KEYS)})")
            extra.pop(k)
    host.update(extra)
    return host


def read_yaml(path):
    """The document, or ConfigError for what stops validation before it starts."""
    try:
        import yaml   # here, so that a missing PyYAML is a message, not a traceback
    except ImportError:
        raise ConfigError("PyYAML is missing: apt-get install python3-yaml")
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise ConfigError(f"{path}: {e.strerror}")
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: YAML error: {e}")
    if not isinstance(doc, dict):
        raise ConfigError(f"{path}: top level must be a map")
    return doc


def parse_hosts(hosts, S, problems):
    if not isinstance(hosts, dict):
        problems.append("hosts: must be a map NAME: 'local' | 'ssh USER@HOST' | 'netns NAME'")
        hosts = {}
    out = {}
    for n, spec in hosts.items():
        if isinstance(spec, dict):
            spec = {k: S(v, f"hosts.{n}.{k}") for k, v in spec.items()}
        else:
            spec = S(spec, f"hosts.{n}")
        h = parse_host(str(n), spec, problems)
        if h:
            out[str(n)] = h
    out.setdefault("local", {"name": "local", "kind": "local"})  # always there
    return out


def load_config(path, variables):
    """The validated configuration; ConfigError listing every problem by key path."""
    doc = read_yaml(path)
    problems = []
    for k in doc:
        if k not in TOP_KEYS:
            problems.append(f"{k}: unknown key ({', '.join(sorted(TOP_KEYS))})")
    S = lambda v, w: subst(v, variables, w, problems)
    cfg = {"file": os.path.abspath(path)}
    cfg["name"] = str(doc.get("name", os.path.splitext(os.path.basename(path))[0]))
    cfg["root"] = os.path.abspath(S(doc.get("root", PROJECT_ROOT), "root"))
    cfg["bin_dir"] = S(doc.get("bin_dir", os.path.join(cfg["root"], "build", "bin")), "bin_dir")
    cfg["run_dir"] = S(doc.get("run_dir", f"/tmp/ssm_launch/{cfg['name']}"), "run_dir")
    cfg["env"] = env_map(doc.get("env"), "env", S, problems)
    if "lcm_url" in doc:
        cfg["env"]["LCM_DEFAULT_URL"] = S(str(doc["lcm_url"]), "lcm_url")
    cfg["hosts"] = parse_hosts(doc.get("hosts") or {"local": "local"}, S, problems)
    procs = doc.get("processes")
    if not isinstance(procs, list) or not procs:
        problems.append("processes: must be a non-empty list")
        procs = []
    names = set()
    parsed = (parse_process(i, p, cfg["hosts"], names, S, problems) for i, p in enumerate(procs))
    cfg["processes"] = [p for p in parsed if p]
    # health waits may name a process of this file: use its health name.
    by_name = {p["name"]: p for p in cfg["processes"]}
    for p in cfg["processes"]:
        for w in p["wait_for"]:
            if w["kind"] == "health" and w["health"] in by_name:
                w["health"] = by_name[w["health"]]["health_name"]
    rs = doc.get("robot_stop")
    if rs is not None and not isinstance(rs, (list, str)):
        problems.append("robot_stop: a command (list or string) that stops the robot")
        rs = None
    if isinstance(rs, str):
        rs = shlex.split(rs)
    cfg["robot_stop"] = [str(S(str(a), "robot_stop")) for a in rs] if rs is not None else None
    if problems:
        raise ConfigError(f"{path}: invalid launch configuration:\n  " + "\n  ".join(problems))
    return cfg


def host_value(cfg, host, key):
    """A host's own root / bin_dir / run_dir, else the file's."""
    return host.get(key, cfg[key])


def proc_payload(cfg, p):
    """What a host-side op needs about one process, with its host's values merged in."""
    host = cfg["hosts"][p["host"]]
    env = dict(cfg["env"])
    env.update(host.get("env") or {})
    env.update(p["env"])
    return {"name": p["name"], "command": p["command"], "args": p["args"], "env": env,
            "bin_dir": host_value(cfg, host, "bin_dir"), "cwd": p["cwd"] or host_value(cfg, host, "root"),
            "run_dir": host_value(cfg, host, "run_dir"), "respawn": p["respawn"],
            "respawn_delay_s": p["respawn_delay_s"], "max_respawns": p["max_respawns"],
            "stop_signal": p["stop_signal"], "stop_timeout_s": p["stop_timeout_s"], "wait_for": p["wait_for"],
            "rt_priority": p["rt_priority"], "cpus": p["cpus"]}


def select(cfg, names):
    """The named processes in the order given; all of them, in file order, for none."""
    if not names:
        return list(cfg["processes"])
    by = {p["name"]: p for p in cfg["processes"]}
    missing = [n for n in names if n not in by]
    if missing:
        raise ConfigError(f"no process named {', '.join(missing)} in {cfg['file']} "
                          f"(have: {', '.join(by)})")
    return [by[n] for n in names]
