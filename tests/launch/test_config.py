"""Loading the shipped launch files, defaults, variables and proc_payload."""
import os
import unittest
from unittest import mock

from support import CELLS, LAUNCH_SCRIPTS, TempDirTest

from ssmlaunch.config import ConfigError, load_config, proc_payload, select

# Every variable the shipped cells use.
VARS = {"SCENARIO": "/s/scenario.yaml", "OUTDIR": "/out", "LCM_URL": "udpm://239.255.76.67:7667?ttl=0",
        "MODE": "static", "TRACKER": "pcl", "BIN": "/b/bin", "FRAMES": "50", "NS": "tns",
        "TRACKER_CONFIG": "/out/launch/tracker.yaml", "MONITOR_CONFIG": "/m/monitor.yaml"}
CHECKOUT = os.path.dirname(os.path.realpath(LAUNCH_SCRIPTS))


def cell(name):
    return load_config(os.path.join(CELLS, name), VARS)


def by_name(cfg):
    return {p["name"]: p for p in cfg["processes"]}


class SimTrial(unittest.TestCase):
    def setUp(self):
        self.cfg = cell("sim_trial.yaml")
        self.p = by_name(self.cfg)

    def test_top_level(self):
        c = self.cfg
        self.assertEqual(c["name"], "trial")
        self.assertEqual(c["run_dir"], "/out/processes/trial")
        self.assertEqual(c["bin_dir"], "/b/bin")
        self.assertEqual(c["root"], CHECKOUT)   # default: this checkout
        self.assertEqual(c["env"], {"LCM_DEFAULT_URL": "udpm://239.255.76.67:7667?ttl=0"})
        self.assertEqual(c["hosts"], {"local": {"name": "local", "kind": "local"}})
        self.assertIsNone(c["robot_stop"])
        self.assertEqual(c["file"], os.path.join(CELLS, "sim_trial.yaml"))

    def test_processes_in_file_order(self):
        self.assertEqual([p["name"] for p in self.cfg["processes"]],
                         ["logger", "tracker", "monitor", "sim", "bridge"])   # the drivers: trial_cell.py

    def test_args_substituted(self):
        self.assertEqual(self.p["tracker"]["args"],
                         ["--config", "/out/launch/tracker.yaml", "--cell", "/s/scenario.yaml", "--impl", "pcl",
                          "--background", "/out/background.yaml"])
        self.assertEqual(self.p["monitor"]["args"], ["--config", "/m/monitor.yaml", "--mode", "static"])
        self.assertEqual(self.p["logger"]["args"], ["-o", "/out/trial.lcm"])

    def test_waits(self):
        self.assertEqual(self.p["logger"]["wait_for"], [])
        self.assertEqual(self.p["tracker"]["wait_for"], [{"kind": "health", "timeout_s": 10.0, "health": "ssm_logger"}])
        self.assertEqual(self.p["sim"]["wait_for"], [{"kind": "health", "timeout_s": 10.0, "health": "ssm_monitor"}])
        self.assertEqual(self.p["bridge"]["wait_for"][0]["tcp_port"], 30002)

    def test_defaults(self):
        p = self.p["sim"]
        self.assertEqual((p["host"], p["respawn"], p["respawn_delay_s"], p["max_respawns"], p["stop_signal"],
                          p["stop_timeout_s"], p["rt_priority"], p["cpus"], p["cwd"], p["env"]),
                         ("local", "never", 1.0, 10, "INT", 5.0, None, None, None, {}))
        self.assertEqual(p["health_name"], "ssm_sim")   # the command's name

    def test_only_the_bridge_is_robot(self):
        self.assertEqual([p["name"] for p in self.cfg["processes"] if p["robot"]], ["bridge"])


class SimBackground(unittest.TestCase):
    def test_values(self):
        cfg = cell("sim_background.yaml")
        p = by_name(cfg)
        self.assertEqual(cfg["name"], "background")
        self.assertEqual(cfg["run_dir"], "/out/processes/background")
        self.assertEqual(list(p), ["sim", "tracker_bg"])   # the drivers: trial_cell.py
        self.assertEqual(p["sim"]["args"], ["--scenario", "/s/scenario.yaml", "--empty"])
        self.assertEqual(p["tracker_bg"]["health_name"], "tracker")   # given, not the process name
        self.assertEqual(p["tracker_bg"]["args"][-4:], ["--record-background", "/out/background.yaml", "--frames", "50"])
        self.assertEqual(p["tracker_bg"]["wait_for"], [{"kind": "health", "timeout_s": 10.0, "health": "scanner_driver"}])
        self.assertFalse(any(q["robot"] for q in cfg["processes"]))


class LabThreePcs(unittest.TestCase):
    def setUp(self):
        self.cfg = cell("lab_three_pcs.yaml")
        self.p = by_name(self.cfg)

    def test_hosts(self):
        h = self.cfg["hosts"]
        self.assertEqual(sorted(h), ["compute", "local", "robot", "scanners"])
        self.assertEqual(h["scanners"], {"name": "scanners", "kind": "ssh", "target": "lab@192.168.10.11"})
        self.assertEqual(h["robot"], {"name": "robot", "kind": "ssh", "target": "lab@192.168.10.13",
                                      "root": "/opt/ssm", "bin_dir": "/opt/ssm/build/bin"})

    def test_processes(self):
        self.assertEqual({n: (p["host"], p["rt_priority"], p["respawn"]) for n, p in self.p.items()},
                         {"driver_left": ("scanners", 21, "on-failure"), "driver_right": ("scanners", 21, "on-failure"),
                          "logger": ("compute", None, "never"), "tracker": ("compute", 22, "on-failure"),
                          "bridge": ("robot", 24, "on-failure"), "monitor": ("robot", 23, "on-failure")})
        self.assertEqual(self.p["driver_right"]["args"][:4], ["--id", "right", "--host", "192.168.0.2"])
        self.assertEqual([w["health"] for w in self.p["monitor"]["wait_for"]], ["tracker", "robot_bridge"])
        self.assertEqual(self.cfg["env"], {"LCM_DEFAULT_URL": "udpm://239.255.76.67:7667?ttl=1"})
        self.assertEqual(self.cfg["run_dir"], "/tmp/ssm_cell")

    def test_payload_takes_the_hosts_values(self):
        robot_side = proc_payload(self.cfg, self.p["bridge"])
        self.assertEqual((robot_side["bin_dir"], robot_side["cwd"], robot_side["run_dir"]),
                         ("/opt/ssm/build/bin", "/opt/ssm", "/tmp/ssm_cell"))
        compute = proc_payload(self.cfg, self.p["logger"])
        self.assertEqual((compute["bin_dir"], compute["cwd"]), (os.path.join(CHECKOUT, "build", "bin"), CHECKOUT))
        self.assertEqual(compute["env"], {"LCM_DEFAULT_URL": "udpm://239.255.76.67:7667?ttl=1"})


class NetnsThreeMachines(unittest.TestCase):
    def test_values(self):
        cfg = cell("netns_three_machines.yaml")
        p = by_name(cfg)
        self.assertEqual({n: h.get("netns") for n, h in cfg["hosts"].items()},
                         {"m1": "tns1", "m2": "tns2", "m3": "tns3", "local": None})
        self.assertEqual(cfg["run_dir"], "/out/processes")
        self.assertEqual({n: q["host"] for n, q in p.items()},
                         {"logger": "m2", "sim": "m1", "driver_left": "m1", "driver_right": "m1", "tracker": "m2",
                          "bridge": "m3", "monitor": "m3"})
        self.assertEqual(p["bridge"]["args"][-2:], ["--controller-host", "10.77.0.1"])
        self.assertEqual(p["driver_left"]["wait_for"][0]["tcp_host"], "10.77.0.1")
        self.assertEqual(p["monitor"]["args"][-1], "static")


class Variables(TempDirTest):
    CELL = "run_dir: ${WHERE}/run\nprocesses: [{name: a, command: sleep, args: ['${N}']}]\n"

    def test_set_then_environment(self):
        with mock.patch.dict(os.environ, {"WHERE": "/from/env", "N": "7"}):
            cfg = self.load(self.CELL, {"WHERE": "/from/set"})
        self.assertEqual(cfg["run_dir"], "/from/set/run")
        self.assertEqual(cfg["processes"][0]["args"], ["7"])

    def test_shipped_cell_without_variables_names_each_key(self):
        with self.assertRaises(ConfigError) as cm:
            load_config(os.path.join(CELLS, "sim_trial.yaml"), {})
        lines = str(cm.exception).split("\n")[1:]
        self.assertEqual(lines[:4], ["  bin_dir: unknown variable ${BIN} (give --set BIN=...)",
                                     "  run_dir: unknown variable ${OUTDIR} (give --set OUTDIR=...)",
                                     "  lcm_url: unknown variable ${LCM_URL} (give --set LCM_URL=...)",
                                     "  processes.logger.args: unknown variable ${OUTDIR} (give --set OUTDIR=...)"])
        self.assertEqual(len(lines), 12)


class Defaults(TempDirTest):
    def test_defaults_from_the_file_name(self):
        cfg = load_config(self.write("my_cell.yaml", "processes: [{name: b, command: robot_bridge}]\n"), {})
        self.assertEqual(cfg["name"], "my_cell")
        self.assertEqual(cfg["run_dir"], "/tmp/ssm_launch/my_cell")
        self.assertEqual(cfg["bin_dir"], os.path.join(CHECKOUT, "build", "bin"))
        self.assertTrue(cfg["processes"][0]["robot"])   # robot_bridge is the robot side by default

    def test_values_given(self):
        cfg = self.load("""
name: n
root: /r
env: {A: 1, B: x}
hosts: {h: {transport: netns ns7, env: {B: host, C: host}}}
robot_stop: "sendcmd --op stop"
processes:
  - name: p
    host: h
    command: /usr/bin/true
    args: "a 'b c'"
    env: {C: proc}
    cwd: /w
    respawn: always
    respawn_delay_s: 0.25
    max_respawns: 3
    stop_signal: sigterm
    stop_timeout_s: 2
    rt_priority: 0
    cpus: "0-1,3"
    robot: true
    wait_for: [{delay_s: 0.5}, {health: p, instance: i1}]
""")
        p = cfg["processes"][0]
        self.assertEqual(cfg["bin_dir"], "/r/build/bin")
        self.assertEqual(cfg["robot_stop"], ["sendcmd", "--op", "stop"])
        self.assertEqual(p["args"], ["a", "b c"])
        self.assertEqual((p["respawn"], p["respawn_delay_s"], p["max_respawns"], p["stop_signal"], p["stop_timeout_s"]),
                         ("always", 0.25, 3, "TERM", 2.0))
        self.assertEqual((p["rt_priority"], p["cpus"], p["robot"], p["health_name"]), (0, [0, 1, 3], True, "true"))
        # a health wait naming a process of the file waits for its health name
        self.assertEqual(p["wait_for"], [{"kind": "delay_s", "timeout_s": 20.0, "delay_s": 0.5},
                                         {"kind": "health", "timeout_s": 20.0, "health": "true", "instance": "i1"}])
        spec = proc_payload(cfg, p)
        self.assertEqual(spec["env"], {"A": "1", "B": "host", "C": "proc"})   # file < host < process
        self.assertEqual((spec["cwd"], spec["bin_dir"]), ("/w", "/r/build/bin"))

    def test_cpu_lists(self):
        for given, cpus in (("1", [1]), ("[2, 0]", [0, 2]), ('"3-5"', [3, 4, 5]), ('"1,1-2"', [1, 2])):
            cfg = self.load(f"processes: [{{name: a, command: x, cpus: {given}}}]\n")
            self.assertEqual(cfg["processes"][0]["cpus"], cpus, given)


class Select(TempDirTest):
    def test_select(self):
        cfg = self.load("processes: [{name: a, command: x}, {name: b, command: x}, {name: c, command: x}]\n")
        self.assertEqual([p["name"] for p in select(cfg, [])], ["a", "b", "c"])
        self.assertEqual([p["name"] for p in select(cfg, ["c", "a"])], ["c", "a"])
        with self.assertRaises(ConfigError) as cm:
            select(cfg, ["a", "nope", "zz"])
        self.assertEqual(str(cm.exception), f"no process named nope, zz in {cfg['file']} (have: a, b, c)")


if __name__ == "__main__":
    unittest.main()
