"""Shared by the launcher's tests: the package on sys.path, temporary launch files."""
import os
import sys
import tempfile
import unittest

LAUNCH_SCRIPTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))),
                              "launch_scripts")
CELLS = os.path.join(LAUNCH_SCRIPTS, "cells")
SCRIPT = os.path.join(LAUNCH_SCRIPTS, "ssm_launch")
sys.path.insert(0, LAUNCH_SCRIPTS)

from ssmlaunch.config import ConfigError, load_config  # noqa: E402


class TempDirTest(unittest.TestCase):
    """self.dir: a fresh directory per test; self.write(name, text) puts a file in it."""

    def setUp(self):
        tmp = tempfile.TemporaryDirectory(prefix="ssm_launch_test.")
        self.addCleanup(tmp.cleanup)
        self.dir = tmp.name

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def load(self, text, variables=None):
        return load_config(self.write("cell.yaml", text), variables or {})

    def problems(self, text, variables=None):
        """The problem lines of a configuration that must be refused."""
        with self.assertRaises(ConfigError) as cm:
            self.load(text, variables)
        head, *lines = str(cm.exception).split("\n")
        self.assertTrue(head.endswith("cell.yaml: invalid launch configuration:"), head)
        return [line.strip() for line in lines]
