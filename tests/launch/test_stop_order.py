"""The stop order: robot STOP, then the robot side, then the rest in reverse start order."""
import contextlib
import io
import json
import os
import subprocess
import time
import unittest
from unittest import mock

from support import CELLS, SCRIPT, TempDirTest

from ssmlaunch import cli
from ssmlaunch.config import load_config
from ssmlaunch.supervise import stop_order


def procs(*names, robots=()):
    return [{"name": n, "robot": n in robots} for n in names]


def names(ps):
    return [p["name"] for p in ps]


class StopOrder(unittest.TestCase):
    def test_whole_cell_robot_first_then_reverse_start_order(self):
        ps = procs("logger", "tracker", "bridge", "monitor", "arm", robots=("bridge", "arm"))
        self.assertEqual(names(stop_order(ps, whole_cell=True)), ["bridge", "arm", "monitor", "tracker", "logger"])

    def test_named_processes_in_the_order_named(self):
        ps = procs("monitor", "bridge", "logger", robots=("bridge",))
        self.assertEqual(names(stop_order(ps, whole_cell=False)), ["monitor", "bridge", "logger"])

    def test_shipped_trial_cell(self):
        vars_ = {k: "/x" for k in ("SCENARIO", "OUTDIR", "LCM_URL", "MODE", "TRACKER", "BIN", "TRACKER_CONFIG",
                                            "MONITOR_CONFIG")}
        cfg = load_config(os.path.join(CELLS, "sim_trial.yaml"), vars_)
        self.assertEqual(names(stop_order(cfg["processes"], whole_cell=True)),
                         ["bridge", "sim", "monitor", "tracker", "logger"])


class CmdStop(TempDirTest):
    """cli.cmd_stop against fake hosts: what it asks for, in which order."""
    CELL = """
run_dir: /nonexistent/run
processes:
  - {name: logger, command: ssm_logger}
  - {name: bridge, command: robot_bridge}
  - {name: tracker, command: tracker}
  - {name: monitor, command: ssm_monitor}
"""

    def run_stop(self, names_):
        cfg = self.load(self.CELL)
        events = []
        fake_op = lambda cfg, p, op: events.append((op, p["name"])) or (0, "stopped")
        fake_status = lambda cfg, p: {"state": f"stopped ({p['name']})"}
        out = io.StringIO()
        with mock.patch.object(cli, "run_host_op", fake_op), mock.patch.object(cli, "status_of", fake_status), \
                mock.patch.object(cli, "robot_stop", lambda cfg: events.append(("robot_stop", None))), \
                contextlib.redirect_stdout(out):
            rc = cli.cmd_stop(cfg, names_)
        return rc, events, out.getvalue().splitlines()

    def test_whole_cell(self):
        rc, events, lines = self.run_stop([])
        self.assertEqual(rc, 0)
        self.assertEqual(events, [("robot_stop", None), ("signal", "bridge"), ("signal", "monitor"),
                                  ("signal", "tracker"), ("signal", "logger")])
        self.assertEqual(lines[0], "bridge           stopped: stopped (bridge)")
        self.assertEqual(len(lines), 4)

    def test_named_no_robot_stop(self):
        rc, events, _ = self.run_stop(["tracker", "bridge"])
        self.assertEqual(events, [("signal", "tracker"), ("signal", "bridge")])


class RobotStop(TempDirTest):
    """How the robot is stopped before anything else."""

    def run_robot_stop(self, text, returncode=0, stderr=""):
        cfg = self.load(text)
        calls = []

        def fake_on_host(host, argv, **kw):
            calls.append((host["name"], argv))
            return subprocess.CompletedProcess(argv, returncode, stdout="", stderr=stderr)
        out = io.StringIO()
        with mock.patch.object(cli, "on_host", fake_on_host), contextlib.redirect_stdout(out):
            cli.robot_stop(cfg)
        return calls, out.getvalue()

    def test_configured_command_on_the_robots_host_with_the_env(self):
        calls, out = self.run_robot_stop("""
env: {A: "1"}
hosts: {r: netns ns1}
robot_stop: [stopper, --now]
processes: [{name: a, command: x}, {name: b, host: r, command: x, robot: true, env: {B: "2"}}]
""")
        self.assertEqual(calls, [("r", ["env", "A=1", "B=2", "stopper", "--now"])])
        self.assertEqual(out, "robot stop: STOP published\n")

    def test_without_robot_stop_sendcmd_from_bin_dir(self):
        os.mkdir(f"{self.dir}/bin")
        tool = self.write("bin/robot_bridge_sendcmd", "#!/bin/sh\n")
        os.chmod(tool, 0o755)
        calls, _ = self.run_robot_stop(f"bin_dir: {self.dir}/bin\nprocesses: [{{name: b, command: robot_bridge}}]\n")
        self.assertEqual(calls, [("local", ["env", tool, "--op", "stop", "--reason", "ssm_launch stop",
                                            "--rate-hz", "20", "--duration-s", "0.3"])])

    def test_sendcmd_missing(self):
        calls, out = self.run_robot_stop(f"bin_dir: {self.dir}\nprocesses: [{{name: b, command: robot_bridge}}]\n")
        self.assertEqual(calls, [])
        self.assertEqual(out, "robot stop: robot_bridge_sendcmd not found; stopping the bridge first instead\n")

    def test_no_robot_and_no_robot_stop_does_nothing(self):
        calls, out = self.run_robot_stop("processes: [{name: a, command: x}]\n")
        self.assertEqual((calls, out), ([], ""))

    def test_robot_stop_without_robot_runs_on_the_first_processs_host(self):
        calls, _ = self.run_robot_stop("hosts: {h: netns n}\nrobot_stop: stop-it\n"
                                       "processes: [{name: a, host: h, command: x}, {name: b, command: x}]\n")
        self.assertEqual(calls, [("h", ["env", "stop-it"])])

    def test_failure_is_reported(self):
        _, out = self.run_robot_stop("robot_stop: [x]\nprocesses: [{name: a, command: x}]\n", 1, "no bus\n")
        self.assertEqual(out, "robot stop: FAILED: no bus\n")


class RealProcesses(TempDirTest):
    """`ssm_launch stop` of a cell of sleeps, run as a command from another cwd."""

    def launch(self, *args):
        return subprocess.run([SCRIPT, "-c", self.cfg, "--set", f"WORK={self.dir}", *args], cwd="/",
                              capture_output=True, text=True, timeout=60)

    def test_stop_order_of_running_processes(self):
        self.cfg = self.write("cell.yaml", """
run_dir: ${WORK}/run
robot_stop: [sh, -c, 'date +%s.%N > ${WORK}/robot_stop.t']
processes:
  - {name: logger, command: sleep, args: ["30"]}
  - {name: tracker, command: sleep, args: ["30"]}
  - {name: bridge, command: sleep, args: ["30"], robot: true}
  - {name: monitor, command: sleep, args: ["30"], stop_signal: TERM}
""")
        self.addCleanup(self.launch, "stop")
        r = self.launch("start")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        for _ in range(100):   # until each supervisor has started its process (status: its pid)
            if all(row["pid"] for row in json.loads(self.launch("status", "--json").stdout)):
                break
            time.sleep(0.05)
        r = self.launch("stop")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.splitlines(), ["robot stop: STOP published",
                                                 "bridge           stopped: stopped (signal 2)",
                                                 "monitor          stopped: stopped (signal 15)",
                                                 "tracker          stopped: stopped (signal 2)",
                                                 "logger           stopped: stopped (signal 2)"])
        with open(f"{self.dir}/robot_stop.t") as f:
            t_robot_stop = float(f.read())
        ended = {}
        for n in ("logger", "tracker", "bridge", "monitor"):
            with open(f"{self.dir}/run/{n}.state") as f:
                st = json.load(f)
            self.assertTrue(st["stop_requested"], n)
            ended[n] = st["ended_at"]
        self.assertLess(t_robot_stop, ended["bridge"])
        self.assertEqual(sorted(ended, key=ended.get), ["bridge", "monitor", "tracker", "logger"])
        self.assertEqual(self.launch("status").returncode, 3)


if __name__ == "__main__":
    unittest.main()
