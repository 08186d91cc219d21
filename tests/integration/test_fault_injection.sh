#!/usr/bin/env bash
# Fault injection during a simulated trial (docs/DESIGN.md#reliability-and-security-rules), in the
# private network namespace ctest gives us. The cell runs from
# launch_scripts/cells/sim_trial.yaml (a copy with respawn: always for the
# pipeline) on config/scenarios/test_fault_injection.yaml: the robot shuttles at
# 0.5 m/s, the mannequin stands 4.2 m away. In scenario time (GROUND_TRUTH's first
# sample is t = 0):
#    8 s kill -9 driver_left   15.3 s kill -9 tracker   23.1 s kill -9 monitor
#   30.7 s kill -9 bridge      44-47 s the sim unplugs the left scanner (port closed)
#   (kill times at different phases of the 8.2 s shuttle cycle)
#   52-64 s the mannequin stands 0.9 m from the rail: the monitor says STOP, and
#   56-59 s a rogue sends an unsigned RESUME as "ssm_monitor" at 50 Hz.
# Checked from the log afterwards, with GROUND_TRUTH as the independent measurement:
#   - before every fault the robot was moving (otherwise the check proves nothing);
#   - it is at rest (|v| <= 0.01 m/s for 0.3 s, not just turning) within BUDGET_S
#     of the fault (bridge
#     command_timeout 0.1 s or tracks timeout 0.5 s, + reaction 0.113 s + braking
#     0.1 s at 0.5 m/s: 1.0 s covers every path);
#   - it does not move again before the faulty part is back (driver: TRACKS OK
#     again; tracker: TRACKS; monitor: its SSM_COMMAND; bridge: ROBOT_STATE) -
#     except at the monitor's degraded cap while one scanner is missing - and it
#     moves again within 8 s after that (respawn, inputs healthy, hold);
#   - during the rogue RESUME it stays at rest and the bridge counts the rejections;
#   - no contact is ever flagged.
# Skips (exit 0, "SKIP: ...") when a binary or python3-yaml is missing.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
BUDGET_S=${BUDGET_S:-1.0}
need_bins skip ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_logtool ssm_health_wait robot_bridge_sendcmd
need_python_yaml
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_fault_test
FAIL_FILES='processes/trial/*.log' FAIL_TAIL=5   # fail shows the end of each trial process's log
launch=("$SRC/launch_scripts/ssm_launch")
scenario=$SRC/config/scenarios/test_fault_injection.yaml

# The trial runner's launch files with the cell's drivers and its tracker config (launch_scripts/trial_cell.py).
cell_out=$(python3 "$SRC/launch_scripts/trial_cell.py" "$scenario" "$work" \
  --background "$SRC/launch_scripts/cells/sim_background.yaml" --trial "$SRC/launch_scripts/cells/sim_trial.yaml")
python3 - "$work/launch/trial.yaml" "$work/cell.yaml" <<'EOF'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
for p in d["processes"]:
    if p["name"] in ("driver_left", "driver_right", "tracker", "bridge", "monitor"):
        p["respawn"] = "always"
        p["respawn_delay_s"] = 0.5
        p["wait_for"] = []
yaml.safe_dump(d, open(sys.argv[2], "w"))
EOF
vars=(--set "SCENARIO=$scenario" --set "OUTDIR=$work" --set "LCM_URL=$LCM_DEFAULT_URL" --set "MODE=dynamic"
      --set "TRACKER=legs" --set "BIN=$BIN" --set "FRAMES=50")
while IFS='=' read -r key value; do [[ $key == *_CONFIG ]] && vars+=(--set "$key=$value"); done <<<"$cell_out"
bg=("${launch[@]}" -c "$work/launch/background.yaml" "${vars[@]}")
L=("${launch[@]}" -c "$work/cell.yaml" "${vars[@]}")
rogue_pid=
cleanup_hook() {
  [[ -n $rogue_pid ]] && kill "$rogue_pid" 2>/dev/null
  "${L[@]}" stop >/dev/null 2>&1 || true
  "${bg[@]}" stop >/dev/null 2>&1 || true
}
cd "$SRC"

echo "== background"
"${bg[@]}" start
"${bg[@]}" wait tracker_bg --timeout-s 40 || fail "background not recorded"
"${bg[@]}" stop >/dev/null

echo "== trial"
"${L[@]}" start
# Scenario time 0 = the first GROUND_TRUTH sample in the (growing) log.
t0_us=
for _ in $(seq 100); do
  # (|| true: the log may not exist yet, and head closes the pipe early)
  t0_us=$({ "$BIN/ssm_logtool" dump --salvage --channel GROUND_TRUTH "$work/trial.lcm" 2>/dev/null |
            head -1 | python3 -c 'import json,sys; l=sys.stdin.readline(); print(json.loads(l)["utime"] if l else "")'; } || true)
  [[ -n $t0_us ]] && break
  sleep 0.1
done
[[ -n $t0_us ]] || fail "no GROUND_TRUTH in the log"
at() {  # at S [OFFSET]: sleep until scenario time S + OFFSET
  local now_us wait_s
  now_us=$(date +%s%6N)
  wait_s=$(python3 -c "print(max(0.0, ($t0_us + ($1 + ${2:-0}) * 1e6 - $now_us) / 1e6))")
  sleep "$wait_s"
}
pid_of() { { "${L[@]}" status "$1" --json || true; } | python3 -c 'import json,sys; print(json.load(sys.stdin)[0]["pid"] or "")'; }
faults=$work/faults.txt
: >"$faults"
for entry in driver_left:8 tracker:15.3 monitor:23.1 bridge:30.7; do
  p=${entry%%:*} s=${entry##*:}
  at "$s" -2
  pid=$(pid_of "$p")
  [[ -n $pid ]] || fail "$p is not running before its kill"
  at "$s"
  kill -9 "$pid"
  echo "$p $(date +%s%6N)" >>"$faults"
  echo "killed $p (pid $pid) at scenario time ${s} s"
done
at 38
for p in driver_left tracker monitor bridge; do
  [[ -n $(pid_of "$p") ]] || fail "$p was not respawned"
done
echo "unplug $((t0_us + 44000000))" >>"$faults"
at 56
echo "rogue $(date +%s%6N)" >>"$faults"
"$BIN/robot_bridge_sendcmd" --op resume --sender ssm_monitor --rate-hz 50 --duration-s 3 --log-level warn &
rogue_pid=$!
wait "$rogue_pid"
rogue_pid=
at 70
"${L[@]}" stop
"$BIN/ssm_logtool" dump --channel 'GROUND_TRUTH|TRACKS|SSM_COMMAND|ROBOT_STATE|HEALTH' "$work/trial.lcm" >"$work/events.jsonl"

python3 - "$work/events.jsonl" "$faults" "$BUDGET_S" <<'EOF' || fail "see the lines above"
import json, sys
truth, tracks, monitor_cmds, states, bridge_health = [], [], [], [], []
for line in open(sys.argv[1]):
    e = json.loads(line)
    ch, t, m = e["channel"], e["utime"], e["msg"]
    if ch == "GROUND_TRUTH": truth.append(m)
    elif ch == "TRACKS": tracks.append((t, m["status"]))
    elif ch == "SSM_COMMAND" and m["sender"] == "ssm_monitor" and any(m["auth_tag"]): monitor_cmds.append(t)
    elif ch == "ROBOT_STATE": states.append(t)
    elif ch == "HEALTH" and m["process"] == "robot_bridge":
        bridge_health.append((t, dict(zip(m["metric_names"], m["metric_values"]))))
faults = [(n, int(t)) for n, t in (l.split() for l in open(sys.argv[2]))]
budget_us = float(sys.argv[3]) * 1e6
def speeds(t0, t1): return [g["tcp_speed_m_s"] for g in truth if t0 <= g["utime"] < t1]
def first(times, after): return next((t for t in times if t > after), None)
ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok &= bool(cond)
check(not any(g["contact"] for g in truth), "no contact flagged in %d truth samples" % len(truth))
for name, t in faults:
    if name == "rogue":
        window = speeds(t, t + 3_000_000)
        check(window and max(window) <= 0.01, f"rogue RESUME: at rest for the 3 s it was sent (max {max(window or [9]):.3f} m/s)")
        before = [h for ht, h in bridge_health if ht < t]
        after = [h for ht, h in bridge_health if ht > t + 3_000_000]
        n0 = before[-1].get("rejected_unsigned", 0) if before else 0
        n1 = after[0].get("rejected_unsigned", 0) if after else 0
        check(n1 - n0 >= 100, f"rogue RESUME: the bridge rejected {n1 - n0:.0f} unsigned commands (about 150 sent)")
        continue
    check(max(speeds(t - 1_000_000, t) or [0]) > 0.05, f"{name}: the robot was moving before")
    # At rest: from then on |v| <= 0.01 m/s for 0.3 s (a shuttle turning is at 0 only briefly).
    rest_t = next((g["utime"] for g in truth if g["utime"] >= t
                   and max(speeds(g["utime"], g["utime"] + 300_000)) <= 0.01), None)
    check(rest_t is not None and rest_t - t <= budget_us,
          f"{name}: at rest {((rest_t - t) / 1e6) if rest_t else float('nan'):.3f} s after (budget {budget_us / 1e6} s)")
    if rest_t is None: continue
    if name in ("driver_left", "unplug"):
        back = first([tt for tt, st in tracks if st == 0], rest_t)   # TRACKS OK: both scanners again
    elif name == "tracker": back = first([tt for tt, _ in tracks], t + 50_000)
    elif name == "monitor": back = first(monitor_cmds, t + 50_000)
    else: back = first(states, t + 50_000)
    check(back is not None, f"{name}: back {((back - t) / 1e6) if back else float('nan'):.2f} s after the fault")
    if back is None: continue
    # With one scanner lost the monitor may release to its degraded cap (0.25 m/s
    # in config/ssm_monitor/nist.yaml) after the hold; without tracker, monitor or
    # bridge nothing may move.
    cap = 0.26 if name in ("driver_left", "unplug") else 0.01
    check(max(speeds(rest_t, back) or [0]) <= cap, f"{name}: at most {cap} m/s until it was back")
    check(max(speeds(back, back + 8_000_000) or [0]) > 0.05, f"{name}: moving again within 8 s after")
sys.exit(0 if ok else 1)
EOF
echo PASS
