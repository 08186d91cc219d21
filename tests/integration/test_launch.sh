#!/usr/bin/env bash
# ssm_launch (launch_scripts/ssm_launch) with health_beacon processes, inside the
# private network namespace ctest gives us:
#   - a broken configuration is refused with every problem named by key path
#   - start waits for another process's HEALTH, a TCP port and a delay, in order
#   - status reports running processes, one log file per process
#   - kill -9 of a respawn:always process -> it comes back (starts 2, crashes 1);
#     a respawn:never process that dies is reported as crashed
#   - rt_priority: SCHED_FIFO N for the process and every thread it starts
#     (again after a respawn), 0 = normal scheduling; cpus: its CPU affinity
#   - stop / restart of one process; stop of the cell stops the robot first
#     (robot_stop command, then the robot process, then the others)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
need_bins skip health_beacon ssm_health_wait
need_python_yaml
launch=("$SRC/launch_scripts/ssm_launch")
make_work ssm_launch_test
cfg=$work/cell.yaml
cleanup_hook() { "${launch[@]}" -c "$cfg" --set "WORK=$work" stop >/dev/null 2>&1; }
# snap: one status snapshot; st NAME FIELD reads it.
snap() { "${L[@]}" status --json >"$work/status.json" || true; }
# sched PID: "POLICY PRIORITY" of every thread of PID, one line each (stat fields 41 and 40).
sched() { for t in /proc/$1/task/*; do awk '{sub(/.*\) /, ""); print $39, $38}' "$t/stat"; done | sort -u; }
st() { python3 -c "import json,sys; r={x['name']:x for x in json.load(open('$work/status.json'))}; print(r['$1']$2)"; }

echo "== 1. a broken configuration names every problem"
cat >"$work/bad.yaml" <<'EOF'
name: bad
hosts: {a: local, b: "ssh", c: "netns"}
processes:
  - {name: x, host: nowhere, command: health_beacon, respawn: sometimes}
  - {name: x, command: health_beacon, wait_for: [{tcp: "nohost"}], colour: blue}
  - {command: health_beacon}
  - {name: y, command: health_beacon, rt_priority: 100, cpus: "1-x"}
EOF
set +e
out=$("${launch[@]}" -c "$work/bad.yaml" check 2>&1)
rc=$?
set -e
echo "$out"
[[ $rc == 2 ]] || fail "bad config: exit $rc, want 2"
for want in "hosts.b:" "hosts.c:" "processes.x.host: 'nowhere'" "processes.x.respawn: 'sometimes'" \
            "processes.x: duplicate name" "processes.x.wait_for[0].tcp: 'nohost'" "processes[1].colour: unknown key" \
            "processes[2].name: required" "processes.y.rt_priority: '100'" "processes.y.cpus: '1-x'"; do
  grep -qF "$want" <<<"$out" || fail "problem '$want' not reported"
done
set +e
"${launch[@]}" -c "$work/missing.yaml" status >/dev/null 2>&1; [[ $? == 2 ]] || fail "missing config must exit 2"
set -e

echo "== 2. start the cell"
# SCHED_FIFO needs root or CAP_SYS_NICE and RT bandwidth (a container may have none).
if chrt -f 7 true 2>/dev/null; then alpha_rt=7 alpha_sched="1 7" alpha_note="SCHED_FIFO 7, "; else
  echo "SKIP the SCHED_FIFO part: chrt -f 7 is not permitted here"; alpha_rt=0 alpha_sched="0 0" alpha_note="normal scheduling, "; fi
cat >"$cfg" <<EOF
name: launch_test
run_dir: \${WORK}/run
bin_dir: $BIN
hosts:
  here: local
robot_stop: [sh, -c, 'date +%s.%N > \${WORK}/robot_stop.t; sleep 0.2']
processes:
  - name: alpha
    host: here
    command: health_beacon
    args: [--name, alpha, --rate, "10"]
    respawn: always
    respawn_delay_s: 0.2
    rt_priority: $alpha_rt
    cpus: 0
  - name: beta
    command: health_beacon
    args: [--name, beta, --start-delay-s, "0.5"]
    rt_priority: 0
    env: {SSM_TEST_VAR: "beta"}
    wait_for: [{health: alpha, instance: alpha, timeout_s: 10}]
  - name: listener
    command: python3
    args: [-c, "import socket,time; s=socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1); s.bind(('127.0.0.1', 47123)); s.listen(); time.sleep(600)"]
  - name: gamma
    command: health_beacon
    args: [--name, gamma]
    robot: true
    wait_for: [{tcp: "127.0.0.1:47123", timeout_s: 10}, {delay_s: 0.3}, {health: beta, instance: beta}]
  - name: shortlived
    command: health_beacon
    args: [--name, short, --exit-after-s, "0.2"]
    respawn: never
  - name: dies
    command: sh
    args: [-c, "sleep 0.2; kill -9 \$\$"]
    respawn: never
EOF
L=("${launch[@]}" -c "$cfg" --set "WORK=$work")
"${L[@]}" check
t0=$(date +%s.%N)
"${L[@]}" start
sleep 2.0
set +e
"${L[@]}" status
rc=$?
set -e
[[ $rc == 3 ]] || fail "status must exit 3 while some processes are not running (got $rc)"
snap
for p in alpha beta listener gamma; do
  [[ $(st $p "['state']") == running ]] || fail "$p is not running"
  [[ -s $work/run/$p.log ]] || fail "no log file for $p"
done
[[ $(st shortlived "['state']") == "exited 0" ]] || fail "shortlived: $(st shortlived "['state']"), want exited 0"
[[ $(st dies "['state']") == "crashed (signal 9)" ]] || fail "dies: $(st dies "['state']"), want crashed (signal 9)"
grep -q "health_beacon beta started" "$work/run/beta.log" || fail "beta's log does not hold its output"
# Policy 1 = SCHED_FIFO, 0 = SCHED_OTHER (normal).
[[ $(sched "$(st alpha "['pid']")") == "$alpha_sched" ]] || fail "alpha's threads: '$(sched "$(st alpha "['pid']")")', want '$alpha_sched'"
[[ $(sched "$(st beta "['pid']")") == "0 0" ]] || fail "beta's threads: '$(sched "$(st beta "['pid']")")', want normal (0 0)"
grep -q "start (${alpha_note}CPU 0)" "$work/run/alpha.log" || fail "alpha's log does not say its scheduling"
[[ $(awk '/^Cpus_allowed_list/ {print $2}' "/proc/$(st alpha "['pid']")/status") == 0 ]] || fail "alpha is not on CPU 0 only"
# Order: beta only after alpha's HEALTH; gamma after beta's (which starts 0.5 s late).
python3 - "$work/run" <<'EOF' || fail "wait_for order not respected"
import json, sys
s = {n: json.load(open(f"{sys.argv[1]}/{n}.state"))["since"] for n in ("alpha", "beta", "gamma")}
print("start times after alpha:", {k: round(v - s["alpha"], 2) for k, v in s.items()})
sys.exit(0 if s["alpha"] < s["beta"] and s["gamma"] - s["beta"] >= 0.5 else 1)
EOF
"$BIN/ssm_health_wait" --process health_beacon --instance gamma --timeout-s 3 || fail "no HEALTH from gamma"
health_out=$("${L[@]}" status --health || true)
grep "health_beacon/beta" <<<"$health_out" || fail "status --health does not list beta"

echo "== 3. kill -9 alpha: respawned"
pid=$(st alpha "['pid']")
kill -9 "$pid"
sleep 2.0
snap
[[ $(st alpha "['state']") == running ]] || fail "alpha not respawned"
[[ $(st alpha "['starts']") == 2 && $(st alpha "['crashes']") == 1 ]] || fail "alpha: want starts 2, crashes 1"
[[ $(st alpha "['pid']") != "$pid" ]] || fail "alpha has the old pid"
[[ $(sched "$(st alpha "['pid']")") == "$alpha_sched" ]] || fail "respawned alpha is not '$alpha_sched'"
"$BIN/ssm_health_wait" --process health_beacon --instance alpha --timeout-s 3 || fail "no HEALTH from respawned alpha"

echo "== 4. stop and restart one process"
"${L[@]}" stop beta
snap
[[ $(st beta "['state']") == stopped* ]] || fail "beta: $(st beta "['state']") after stop"
[[ $(st alpha "['state']") == running ]] || fail "stopping beta stopped alpha"
"${L[@]}" restart beta
sleep 1.0
snap
[[ $(st beta "['state']") == running ]] || fail "beta not running after restart"

echo "== 5. stop the cell: robot first"
"${L[@]}" stop
snap
for p in alpha beta listener gamma; do
  [[ $(st $p "['state']") == stopped* ]] || fail "$p: $(st $p "['state']") after stop"
done
python3 - "$work" <<'EOF' || fail "the robot was not stopped first"
import json, sys
w = sys.argv[1]
t_stop = float(open(f"{w}/robot_stop.t").read())
e = {n: json.load(open(f"{w}/run/{n}.state"))["ended_at"] for n in ("alpha", "beta", "listener", "gamma")}
print("ended after robot_stop:", {k: round(v - t_stop, 2) for k, v in e.items()})
sys.exit(0 if t_stop < e["gamma"] < min(e["alpha"], e["beta"], e["listener"]) else 1)
EOF
pgrep -f "health_beacon --name (alpha|beta|gamma)" && fail "beacons still running after stop"
echo PASS
