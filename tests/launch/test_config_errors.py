"""Every way the loader refuses a launch file, each named by its key path."""
import sys
import unittest
from unittest import mock

from support import TempDirTest

from ssmlaunch.config import ConfigError, load_config

PROCESS_KEYS = ("args, command, cpus, cwd, env, health_name, host, max_respawns, name, respawn, "
                "respawn_delay_s, robot, rt_priority, stop_signal, stop_timeout_s, wait_for")
HOST_FORMS = "'local', 'ssh USER@HOST' or 'netns NAME'"


def one(fields):
    """A file with one process `p` (command x) plus the given flow-map fields."""
    return f"processes: [{{name: p, command: x, {fields}}}]\n"


class Fatal(TempDirTest):
    """Problems that stop the loader before it can look at keys."""

    def message(self, path):
        with self.assertRaises(ConfigError) as cm:
            load_config(path, {})
        return str(cm.exception)

    def test_missing_file(self):
        path = f"{self.dir}/none.yaml"
        self.assertEqual(self.message(path), f"{path}: No such file or directory")

    def test_yaml_syntax(self):
        path = self.write("bad.yaml", "a: [1\n")
        self.assertTrue(self.message(path).startswith(f"{path}: YAML error: while parsing a flow sequence"))

    def test_top_level_not_a_map(self):
        path = self.write("list.yaml", "- 1\n- 2\n")
        self.assertEqual(self.message(path), f"{path}: top level must be a map")

    def test_empty_file(self):
        path = self.write("empty.yaml", "")
        self.assertEqual(self.message(path), f"{path}: top level must be a map")

    def test_pyyaml_missing(self):
        with mock.patch.dict(sys.modules, {"yaml": None}):   # import yaml -> ImportError
            self.assertEqual(self.message(self.write("c.yaml", one(""))),
                             "PyYAML is missing: apt-get install python3-yaml")


class TopLevel(TempDirTest):
    def test_unknown_key(self):
        self.assertEqual(self.problems("colour: blue\n" + one("")),
                         ["colour: unknown key (bin_dir, env, hosts, lcm_url, name, processes, robot_stop, root, "
                          "run_dir)"])

    def test_unknown_variable_at_top_level(self):
        self.assertEqual(self.problems("run_dir: ${NOPE_A}\nlcm_url: ${NOPE_B}\nenv: {K: '${NOPE_C}'}\n" + one("")),
                         ["run_dir: unknown variable ${NOPE_A} (give --set NOPE_A=...)",
                          "env.K: unknown variable ${NOPE_C} (give --set NOPE_C=...)",
                          "lcm_url: unknown variable ${NOPE_B} (give --set NOPE_B=...)"])

    def test_processes_missing_empty_or_not_a_list(self):
        for doc in ("name: x\n", "processes: []\n", "processes: {a: 1}\n"):
            self.assertEqual(self.problems(doc), ["processes: must be a non-empty list"], doc)

    def test_robot_stop_wrong_type(self):
        self.assertEqual(self.problems("robot_stop: {op: stop}\n" + one("")),
                         ["robot_stop: a command (list or string) that stops the robot"])

    def test_robot_stop_unknown_variable(self):
        self.assertEqual(self.problems("robot_stop: [stop, '${NOPE}']\n" + one("")),
                         ["robot_stop: unknown variable ${NOPE} (give --set NOPE=...)"])


class Hosts(TempDirTest):
    def hosts(self, text):
        return self.problems(f"hosts: {text}\n" + one(""))

    def test_not_a_map(self):
        self.assertEqual(self.hosts("[a, b]"), ["hosts: must be a map NAME: 'local' | 'ssh USER@HOST' | 'netns NAME'"])

    def test_bad_transports(self):
        self.assertEqual(self.hosts('{b: "ssh", c: "netns", f: "ssh a b", g: "telnet x", e: 5, d: {root: /r}}'),
                         [f"hosts.b: 'ssh' is not {HOST_FORMS}", f"hosts.c: 'netns' is not {HOST_FORMS}",
                          f"hosts.f: 'ssh a b' is not {HOST_FORMS}", f"hosts.g: 'telnet x' is not {HOST_FORMS}",
                          f"hosts.e: must be {HOST_FORMS}", f"hosts.d: must be {HOST_FORMS}"])

    def test_unknown_key(self):
        self.assertEqual(self.hosts("{d: {transport: local, colour: red}}"),
                         ["hosts.d.colour: unknown key (root, bin_dir, run_dir, env)"])

    def test_unknown_variable(self):
        self.assertEqual(self.hosts("{a: 'ssh ${NOPE_T}', b: {transport: local, root: '${NOPE_R}'}}"),
                         ["hosts.a: unknown variable ${NOPE_T} (give --set NOPE_T=...)",
                          "hosts.b.root: unknown variable ${NOPE_R} (give --set NOPE_R=...)"])

    def test_process_on_unknown_host(self):
        self.assertEqual(self.problems("hosts: {a: local}\n" + one("host: b")), ["processes.p.host: 'b' is not in hosts"])


class Process(TempDirTest):
    def test_not_a_map(self):
        self.assertEqual(self.problems("processes: [7]\n"), ["processes[0]: must be a map"])

    def test_unknown_key_named_by_index(self):
        self.assertEqual(self.problems("processes: [{name: a, command: x}, {name: b, command: x, colour: blue}]\n"),
                         [f"processes[1].colour: unknown key ({PROCESS_KEYS})"])

    def test_name_required_and_spelled(self):
        for fields in ("command: x", "name: 'a b', command: x", "name: 5, command: x", "name: '', command: x"):
            self.assertEqual(self.problems(f"processes: [{{{fields}}}]\n"),
                             ["processes[0].name: required, letters, digits, _ . -"], fields)

    def test_duplicate_name(self):
        self.assertEqual(self.problems("processes: [{name: a, command: x}, {name: a, command: y}]\n"),
                         ["processes.a: duplicate name"])

    def test_command_required(self):
        for fields in ("name: p", "name: p, command: ''", "name: p, command: [a, b]"):
            self.assertEqual(self.problems(f"processes: [{{{fields}}}]\n"), ["processes.p.command: required"], fields)

    def test_args_type(self):
        self.assertEqual(self.problems(one("args: {a: 1}")), ["processes.p.args: must be a list or a string"])

    def test_respawn(self):
        self.assertEqual(self.problems(one("respawn: sometimes")),
                         ["processes.p.respawn: 'sometimes' is not one of never, on-failure, always"])

    def test_stop_signal(self):
        self.assertEqual(self.problems(one("stop_signal: SIGUSR1")),
                         ["processes.p.stop_signal: 'USR1' is not one of INT, TERM, KILL, HUP"])

    def test_numbers(self):
        for field in ("respawn_delay_s: soon", "stop_timeout_s: [1]", "max_respawns: many"):
            self.assertEqual(self.problems(one(field)),
                             ["processes.p: respawn_delay_s, stop_timeout_s and max_respawns must be numbers"], field)

    def test_rt_priority(self):
        for given in ("100", "-1", "high", "1.5"):
            self.assertEqual(self.problems(one(f"rt_priority: {given}")),
                             [f"processes.p.rt_priority: '{given}' is not 0 (normal scheduling) "
                              "or a SCHED_FIFO priority 1-99"], given)

    def test_rt_priority_from_a_variable(self):
        self.assertEqual(self.load(one("rt_priority: '${RT}'"), {"RT": "42"})["processes"][0]["rt_priority"], 42)
        self.assertEqual(self.problems(one("rt_priority: '${RT}'")),
                         ["processes.p.rt_priority: unknown variable ${RT} (give --set RT=...)",
                          "processes.p.rt_priority: '${RT}' is not 0 (normal scheduling) or a SCHED_FIFO priority 1-99"])

    def test_cpus(self):
        for given in ('"1-x"', '"3-1"', '"-1"', "[0, a]"):
            shown = given.strip('"').replace("[0, a]", "[0, 'a']")
            self.assertEqual(self.problems(one(f"cpus: {given}")),
                             [f"processes.p.cpus: '{shown}' is not a CPU list (e.g. 0, [0, 1] or \"0-1,3\")"], given)
        self.assertEqual(self.problems(one("cpus: []")), ["processes.p.cpus: empty CPU list"])

    def test_unknown_variables_by_key(self):
        self.assertEqual(self.problems("processes: [{name: p, command: '${V1}', args: ['${V2}'], env: {E: '${V3}'}, "
                                       "cwd: '${V4}', cpus: '${V5}'}]\n", {"V5": "0"}),
                         ["processes.p.command: unknown variable ${V1} (give --set V1=...)",
                          "processes.p.args: unknown variable ${V2} (give --set V2=...)",
                          "processes.p.env.E: unknown variable ${V3} (give --set V3=...)",
                          "processes.p.cwd: unknown variable ${V4} (give --set V4=...)"])


class WaitFor(TempDirTest):
    def waits(self, text):
        return self.problems(one(f"wait_for: {text}"))

    def test_not_a_list(self):
        self.assertEqual(self.waits("{delay_s: 1}"), ["processes.p.wait_for: must be a list"])

    def test_entries(self):
        self.assertEqual(self.waits("[3, {}, {health: a, tcp: 'b:1'}, {delay_s: x}, {delay_s: 1, bogus: 2}, "
                                    "{tcp: nohost}, {tcp: 'h:port'}]"),
                         ["processes.p.wait_for[0]: must be a map with one of health, tcp, delay_s",
                          "processes.p.wait_for[1]: needs exactly one of health, tcp, delay_s",
                          "processes.p.wait_for[2]: needs exactly one of health, tcp, delay_s",
                          "processes.p.wait_for[3].delay_s: not a number",
                          "processes.p.wait_for[4].bogus: unknown key",
                          "processes.p.wait_for[5].tcp: 'nohost' is not HOST:PORT",
                          "processes.p.wait_for[6].tcp: 'h:port' is not HOST:PORT"])

    def test_timeout_not_a_number(self):
        self.assertEqual(self.waits("[{delay_s: 1, timeout_s: soon}]"),
                         ["processes.p.wait_for[0].timeout_s: not a number"])


class Env(TempDirTest):
    def test_env_not_a_map(self):
        self.assertEqual(self.problems("env: [A=1]\n" + one("env: 'B=2'")),
                         ["env: must be a map of NAME: value",
                          "processes.p.env: must be a map of NAME: value"])


class RobotStopString(TempDirTest):
    def test_scalar_is_refused_not_a_crash(self):
        self.assertEqual(self.problems("robot_stop: 5\n" + one("")),
                         ["robot_stop: a command (list or string) that stops the robot"])

    def test_string_gets_variables_substituted(self):
        self.assertEqual(self.problems("robot_stop: 'stop ${NOPE}'\n" + one("")),
                         ["robot_stop: unknown variable ${NOPE} (give --set NOPE=...)"])


class EveryProblemAtOnce(TempDirTest):
    """One file with many problems: all are listed, in file order."""

    def test_all_listed_in_order(self):
        got = self.problems("""
name: bad
hosts: {a: local, b: "ssh", c: "netns", d: {transport: local, colour: red}, e: 5, f: "ssh a b"}
colour: x
robot_stop: {a: 1}
processes:
  - {name: x, host: nowhere, command: health_beacon, respawn: sometimes}
  - {name: x, command: health_beacon, wait_for: [{tcp: "nohost"}], colour: blue}
  - {command: health_beacon}
  - {name: y, command: health_beacon, rt_priority: 100, cpus: "1-x"}
  - {name: z, command: "${NOPE_VAR}", args: {a: 1}, stop_signal: USR1, wait_for: {a: 1}}
  - {name: w, args: "a 'b c'", max_respawns: many, wait_for: [3, {}, {health: a, tcp: "b:1"}, {delay_s: x}, {delay_s: 1, bogus: 2}], cpus: []}
  - 7
  - {name: "bad name", command: x}
  - {name: v, command: x, rt_priority: "${RT}", cpus: "3-1"}
""")
        self.assertEqual(got, [
            "colour: unknown key (bin_dir, env, hosts, lcm_url, name, processes, robot_stop, root, run_dir)",
            f"hosts.b: 'ssh' is not {HOST_FORMS}",
            f"hosts.c: 'netns' is not {HOST_FORMS}",
            "hosts.d.colour: unknown key (root, bin_dir, run_dir, env)",
            f"hosts.e: must be {HOST_FORMS}",
            f"hosts.f: 'ssh a b' is not {HOST_FORMS}",
            "processes.x.host: 'nowhere' is not in hosts",
            "processes.x.respawn: 'sometimes' is not one of never, on-failure, always",
            f"processes[1].colour: unknown key ({PROCESS_KEYS})",
            "processes.x: duplicate name",
            "processes.x.wait_for[0].tcp: 'nohost' is not HOST:PORT",
            "processes[2].name: required, letters, digits, _ . -",
            "processes.y.rt_priority: '100' is not 0 (normal scheduling) or a SCHED_FIFO priority 1-99",
            "processes.y.cpus: '1-x' is not a CPU list (e.g. 0, [0, 1] or \"0-1,3\")",
            "processes.z.args: must be a list or a string",
            "processes.z.stop_signal: 'USR1' is not one of INT, TERM, KILL, HUP",
            "processes.z.wait_for: must be a list",
            "processes.z.command: unknown variable ${NOPE_VAR} (give --set NOPE_VAR=...)",
            "processes.w.command: required",
            "processes.w.wait_for[0]: must be a map with one of health, tcp, delay_s",
            "processes.w.wait_for[1]: needs exactly one of health, tcp, delay_s",
            "processes.w.wait_for[2]: needs exactly one of health, tcp, delay_s",
            "processes.w.wait_for[3].delay_s: not a number",
            "processes.w.wait_for[4].bogus: unknown key",
            "processes.w: respawn_delay_s, stop_timeout_s and max_respawns must be numbers",
            "processes.w.cpus: empty CPU list",
            "processes[6]: must be a map",
            "processes[7].name: required, letters, digits, _ . -",
            "processes.v.rt_priority: unknown variable ${RT} (give --set RT=...)",
            "processes.v.rt_priority: '${RT}' is not 0 (normal scheduling) or a SCHED_FIFO priority 1-99",
            "processes.v.cpus: '3-1' is not a CPU list (e.g. 0, [0, 1] or \"0-1,3\")",
            "robot_stop: a command (list or string) that stops the robot",
        ])


if __name__ == "__main__":
    unittest.main()
