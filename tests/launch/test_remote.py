"""How host ops reach a process's host: the commands run for ssh and netns hosts."""
import json
import os
import shlex
import subprocess
import unittest
from unittest import mock

from support import LAUNCH_SCRIPTS, TempDirTest

from ssmlaunch import remote

CELL = """
run_dir: {dir}/run
hosts:
  far: {{transport: ssh lab@10.0.0.9, root: /opt/ssm}}
  ns: netns cellns
processes:
  - {{name: a, host: far, command: x}}
  - {{name: b, host: ns, command: x}}
  - {{name: c, command: x}}
"""


class HostOps(TempDirTest):
    def setUp(self):
        super().setUp()
        self.cfg = self.load(CELL.format(dir=self.dir))
        self.p = {p["name"]: p for p in self.cfg["processes"]}
        self.calls = []

    def answer(self, stdout, stderr="", rc=0):
        def fake_run(argv, **kw):
            self.calls.append(argv)
            return subprocess.CompletedProcess(argv, rc, stdout=stdout, stderr=stderr)
        return mock.patch.object(remote.subprocess, "run", fake_run)

    def test_transport_prefixes(self):
        h = self.cfg["hosts"]
        self.assertEqual(remote.transport_prefix(h["far"]), ["ssh", "-o", "BatchMode=yes", "lab@10.0.0.9"])
        self.assertEqual(remote.transport_prefix(h["ns"]), ["ip", "netns", "exec", "cellns"])
        self.assertEqual(remote.transport_prefix(h["local"]), [])

    def test_ssh_runs_the_script_of_that_hosts_checkout_as_one_shell_command(self):
        with self.answer('{"name": "a", "running": true, "state": "running"}\n'):
            st = remote.status_of(self.cfg, self.p["a"])
        self.assertEqual(st, {"name": "a", "running": True, "state": "running"})
        (argv,) = self.calls
        self.assertEqual(argv[:4], ["ssh", "-o", "BatchMode=yes", "lab@10.0.0.9"])
        self.assertEqual(len(argv), 5)
        remote_argv = shlex.split(argv[4])
        self.assertEqual(remote_argv[:3], ["python3", "/opt/ssm/launch_scripts/ssm_launch", "_status"])
        self.assertEqual(json.loads(remote_argv[3])["cwd"], "/opt/ssm")

    def test_netns_runs_this_script(self):
        with self.answer("stopped\n"):
            self.assertEqual(remote.run_host_op(self.cfg, self.p["b"], "signal"), (0, "stopped"))
        (argv,) = self.calls
        self.assertEqual(argv[:6], ["ip", "netns", "exec", "cellns", "python3",
                                    os.path.join(LAUNCH_SCRIPTS, "ssm_launch")])
        self.assertEqual(argv[6], "_signal")
        self.assertEqual(json.loads(argv[7])["name"], "b")

    def test_no_answer_is_unknown(self):
        with self.answer("", "ssh: connect to host 10.0.0.9 port 22: Connection refused", 255):
            st = remote.status_of(self.cfg, self.p["a"])
        self.assertEqual(st, {"name": "a", "running": False,
                              "state": "unknown (ssh: connect to host 10.0.0.9 port 22: Connection refused)"})

    def test_local_runs_in_process(self):
        with self.answer("must not be used"):
            st = remote.status_of(self.cfg, self.p["c"])
        self.assertEqual(self.calls, [])
        self.assertEqual((st["name"], st["state"], st["log"]), ("c", "never started", f"{self.dir}/run/c.log"))

    def test_on_host_quotes_for_ssh(self):
        with self.answer(""):
            remote.on_host(self.cfg["hosts"]["far"], ["env", "A=b c", "tool"])
        self.assertEqual(self.calls, [["ssh", "-o", "BatchMode=yes", "lab@10.0.0.9", "env 'A=b c' tool"]])


if __name__ == "__main__":
    unittest.main()
