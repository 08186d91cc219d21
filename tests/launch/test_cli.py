"""The command line: output, exit codes, running from any cwd or through a symlink."""
import contextlib
import io
import os
import subprocess
import unittest
from unittest import mock

from support import CELLS, SCRIPT, TempDirTest

from ssmlaunch import cli

TRIAL_VARS = ["--set", "SCENARIO=/s.yaml", "--set", "OUTDIR=/o", "--set", "LCM_URL=udpm://x", "--set", "MODE=dynamic",
              "--set", "TRACKER=legs", "--set", "BIN=/b", "--set", "TRACKER_CONFIG=/t.yaml", "--set", "MONITOR_CONFIG=/m.yaml"]


def run(*args, script=SCRIPT, cwd="/"):
    return subprocess.run([script, *args], cwd=cwd, capture_output=True, text=True, timeout=60)


class Command(TempDirTest):
    def test_check_from_another_cwd_through_a_symlink(self):
        link = os.path.join(self.dir, "ssm_launch")
        os.symlink(SCRIPT, link)
        r = run("-c", os.path.join(CELLS, "sim_trial.yaml"), *TRIAL_VARS, "check", script=link, cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "cell trial: 1 hosts, 5 processes, run_dir /o/processes/trial")
        self.assertEqual(lines[5], "  bridge           on local    robot_bridge --config config/robot_bridge/sim.yaml "
                                   "--cell /s.yaml  [respawn never, robot, waits tcp=30002]")

    def test_check_shows_scheduling_and_waits(self):
        path = self.write("c.yaml", "processes: [{name: a, command: sleep, args: ['1'], robot: true, rt_priority: 5,"
                                    " cpus: [0, 1], wait_for: [{delay_s: 0.5}, {health: b}]}]\n")
        r = run("-c", path, "check")
        self.assertEqual(r.stdout.splitlines()[1], "  a                on local    sleep 1  [respawn never, robot, "
                                                   "waits delay_s=0.5; health=b, SCHED_FIFO 5, CPU 0,1]")

    def test_usage_and_configuration_errors_exit_2(self):
        trial = os.path.join(CELLS, "sim_trial.yaml")
        for args, stderr in (
                (["-c", trial, "--set", "FOO", "check"], "ssm_launch: --set FOO: expected KEY=VALUE\n"),
                (["-c", "/nonexistent.yaml", "status"], "ssm_launch: /nonexistent.yaml: No such file or directory\n"),
                (["-c", trial, *TRIAL_VARS, "status", "nope"], f"ssm_launch: no process named nope in {trial} "
                 "(have: logger, tracker, monitor, sim, bridge)\n"),
                (["-c", trial, *TRIAL_VARS, "wait"], "ssm_launch: wait needs exactly one process name\n")):
            r = run(*args)
            self.assertEqual((r.returncode, r.stderr, r.stdout), (2, stderr, ""), args)
        r = run("-c", trial, "frobnicate")
        self.assertEqual(r.returncode, 2)
        self.assertIn("invalid choice: 'frobnicate'", r.stderr)

    def test_bad_configuration_names_the_key(self):
        r = run("-c", self.write("c.yaml", "processes: [{name: a, command: x, respawn: sometimes}]\n"), "check")
        self.assertEqual(r.returncode, 2)
        self.assertIn("\n  processes.a.respawn: 'sometimes' is not one of never, on-failure, always\n", r.stderr)

    def test_status_of_a_cell_not_running_exits_3(self):
        r = run("-c", self.write("c.yaml", f"run_dir: {self.dir}/run\nprocesses: [{{name: a, command: x}}]\n"),
                "status")
        self.assertEqual(r.returncode, 3)
        self.assertEqual(r.stdout.splitlines()[1].split()[:4], ["a", "local", "never", "started"])

    def test_start_exits_1_when_a_wait_fails(self):
        path = self.write("c.yaml", f"run_dir: {self.dir}/run\nprocesses: [{{name: a, command: x, "
                                    "wait_for: [{tcp: '127.0.0.1:1', timeout_s: 0.2}]}]\n")
        r = run("-c", path, "start")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stdout, "a                waiting for 127.0.0.1:1\n"
                                   "a                NOT started: nothing listens on 127.0.0.1:1\n")
        self.assertFalse(os.path.exists(f"{self.dir}/run/a.pid"))


class Wait(TempDirTest):
    def wait(self, states, timeout_s=5.0):
        cfg = self.load("processes: [{name: a, command: x}]\n")
        answers = iter(states)
        out = io.StringIO()
        with mock.patch.object(cli, "status_of", lambda cfg, p: next(answers)), contextlib.redirect_stdout(out):
            return cli.cmd_wait(cfg, ["a"], timeout_s), out.getvalue()

    def test_exit_code_of_the_process(self):
        running = {"running": True}
        self.assertEqual(self.wait([running, {"running": False, "state": "exited 0", "last_exit": 0}]),
                         (0, "a: exited 0\n"))
        self.assertEqual(self.wait([{"running": False, "state": "crashed (exit 3)", "last_exit": 3}])[0], 3)
        self.assertEqual(self.wait([{"running": False, "state": "crashed (signal 9)", "last_exit": -9}])[0], 1)

    def test_timeout_124(self):
        rc, out = self.wait(iter(lambda: {"running": True}, None), timeout_s=0.3)
        self.assertEqual((rc, out), (124, "a: still running after 0.3 s\n"))


if __name__ == "__main__":
    unittest.main()
