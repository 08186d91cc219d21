"""launch_scripts/trial_cell.py: one driver per scanner of the scenario's cell, the tracker config's senders."""
import contextlib
import io
import os

import yaml

from support import CELLS, TempDirTest

import trial_cell
from ssmlaunch.config import load_config
from ssmlaunch.supervise import stop_order

VARS = {"SCENARIO": "/s.yaml", "OUTDIR": "/o", "LCM_URL": "udpm://x", "MODE": "dynamic", "TRACKER": "legs",
        "BIN": "/b", "FRAMES": "50", "TRACKER_CONFIG": "/t.yaml", "MONITOR_CONFIG": "/m.yaml"}
SCANNERS = """
  scanners:
    - {id: north, x: 0, y: 4, yaw_deg: -90, fov_deg: 270, resolution_deg: 0.25, rate_hz: 25,
       range_max_m: 20, noise_m: 0.01, port: 2201, protocol: scip2}
    - {id: west, x: -2, y: 0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.25, rate_hz: 25,
       range_max_m: 20, noise_m: 0.01, port: 2202}
"""
TRACKER = """cell: ../cells/c.yaml
scans: {key_files: [../keys/k.key], senders: {west: west_driver, gone: scanner_gone}}
signing: {sender: tracker, key_file: /abs/k.key}
"""


class TrialCell(TempDirTest):
    def run_it(self, scenario_text, *extra, cell_text=None):
        os.makedirs(os.path.join(self.dir, "scen"))
        os.makedirs(os.path.join(self.dir, "cfg", "tracker"))
        if cell_text:
            self.write("cell.yaml", cell_text)
        self.write("cfg/tracker/t.yaml", TRACKER)
        self.write("mon.yaml", "ssm_monitor: {}\n")
        scenario = self.write("scen/s.yaml", scenario_text)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = trial_cell.main([scenario, os.path.join(self.dir, "out"), "--background",
                                  os.path.join(CELLS, "sim_background.yaml"), "--trial",
                                  os.path.join(CELLS, "sim_trial.yaml"), *extra])
        self.assertEqual(rc, 0)
        return dict(line.split("=", 1) for line in out.getvalue().splitlines())

    def launch(self, phase):
        return load_config(os.path.join(self.dir, "out", "launch", phase + ".yaml"), VARS)

    def test_drivers_after_the_sim_with_id_port_protocol(self):
        t = os.path.join(self.dir, "cfg/tracker/t.yaml")
        printed = self.run_it("cell:" + SCANNERS, "--tracker-config", t,
                              "--monitor-config", os.path.join(self.dir, "mon.yaml"))
        self.assertEqual(printed["SCANNERS"], "north:scip2:2201,west:cola-a:2202")
        trial = {p["name"]: p for p in self.launch("trial")["processes"]}
        self.assertEqual(list(trial), ["logger", "tracker", "monitor", "sim", "driver_north", "driver_west", "bridge"])
        self.assertEqual(trial["driver_north"]["args"],
                         ["--id", "north", "--host", "127.0.0.1", "--port", "2201", "--protocol", "scip2",
                          "--key-file", "config/keys/demo_cell.key"])
        self.assertEqual(trial["driver_west"]["args"][6:8], ["--protocol", "cola-a"])   # the default
        self.assertEqual(trial["driver_west"]["wait_for"],
                         [{"kind": "tcp", "timeout_s": 10.0, "tcp_host": "127.0.0.1", "tcp_port": 2202}])
        self.assertEqual([p["name"] for p in stop_order(list(trial.values()), whole_cell=True)],
                         ["bridge", "driver_west", "driver_north", "sim", "monitor", "tracker", "logger"])
        self.assertEqual([p["name"] for p in self.launch("background")["processes"]],
                         ["sim", "driver_north", "driver_west", "tracker_bg"])

    def test_tracker_config_senders_and_paths(self):
        printed = self.run_it("cell:" + SCANNERS + "trial: {tracker_config: ../cfg/tracker/t.yaml, "
                              "monitor_config: ../mon.yaml}\n")
        self.assertEqual(printed["MONITOR_CONFIG"], os.path.join(self.dir, "mon.yaml"))
        self.assertEqual(printed["TRACKER_CONFIG"], os.path.join(self.dir, "out", "launch", "tracker.yaml"))
        with open(printed["TRACKER_CONFIG"]) as f:
            cfg = yaml.safe_load(f)
        # The config's own sender kept, scanner_<id> for the other, the unknown one dropped.
        self.assertEqual(cfg["scans"]["senders"], {"north": "scanner_north", "west": "west_driver"})
        self.assertEqual(cfg["scans"]["key_files"], [os.path.join(self.dir, "cfg", "keys", "k.key")])
        self.assertEqual(cfg["cell"], os.path.join(self.dir, "cfg", "cells", "c.yaml"))
        self.assertEqual(cfg["signing"]["key_file"], "/abs/k.key")

    def test_background_none_in_the_tracker_config_stays_a_word(self):
        global TRACKER
        saved = TRACKER
        TRACKER = saved + "background: none\n"
        try:
            printed = self.run_it("cell:" + SCANNERS + "trial: {tracker_config: ../cfg/tracker/t.yaml, "
                                  "monitor_config: ../mon.yaml}\n")
        finally:
            TRACKER = saved
        with open(printed["TRACKER_CONFIG"]) as f:
            self.assertEqual(yaml.safe_load(f)["background"], "none")

    def test_cell_path_device_profiles_and_a_driver_kept(self):
        custom = self.write("trial.yaml", "processes:\n  - {name: sim, command: ssm_sim}\n"
                                          "  - {name: driver_west, command: faked_driver}\n")
        os.makedirs(os.path.join(self.dir, "config", "devices"))
        self.write("config/devices/dev1.yaml", "device: {protocol: cola-b, port: 2112}\n")
        self.write("p.yaml", "device: {protocol: scip2, port: 10940}\n")
        cell = ("cell:\n  scanners:\n    - {id: west, port: 2202}\n    - {id: a, device: dev1}\n"
                "    - {id: b, device: dev1, port: 2113, protocol: cola-a}\n    - {id: c, device: p.yaml}\n")
        printed = self.run_it("cell: ../cell.yaml\n", "--trial", custom, cell_text=cell)
        # From the profile (found from the cell file's directory), the entry's keys over it.
        self.assertEqual(printed["SCANNERS"], "west:cola-a:2202,a:cola-b:2112,b:cola-a:2113,c:scip2:10940")
        trial = {p["name"]: p for p in self.launch("trial")["processes"]}
        self.assertEqual(list(trial), ["sim", "driver_a", "driver_b", "driver_c", "driver_west"])
        self.assertEqual(trial["driver_west"]["command"], "faked_driver")
        self.assertEqual(trial["driver_a"]["args"][4:8], ["--port", "2112", "--protocol", "cola-b"])

    def test_unknown_device_is_a_problem(self):
        scenario = self.write("s.yaml", "cell:\n  scanners: [{id: x, device: nonesuch_device}]\n")
        with self.assertRaisesRegex(trial_cell.Problem, "device 'nonesuch_device': no device profile"):
            trial_cell.main([scenario, self.dir, "--background", "b", "--trial", "t"])

    def test_no_scanners_is_a_problem(self):
        scenario = self.write("s.yaml", "cell: {name: x}\n")
        with self.assertRaises(trial_cell.Problem):
            trial_cell.main([scenario, self.dir, "--background", "b", "--trial", "t"])
