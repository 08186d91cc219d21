#!/usr/bin/env bash
# Fault injection during a simulated trial (SPEC section 13; issue 6 item 8), in the
# private network namespace ctest gives us. The cell runs from
# launch_scripts/cells/sim_trial.yaml (respawn: always for the pipeline, set here
# by a copy) on a 45 s standing-mannequin scenario. In turn, once the robot moves:
#   kill -9 driver_left, tracker, monitor, bridge
# and from GROUND_TRUTH (the independent measurement) afterwards:
#   - the robot is at rest (|v| <= 0.01 m/s) within BUDGET_S of each kill
#     (bridge command_timeout 0.1 s + controller watchdog 0.2 s + reaction 0.113 s
#     + braking 0.1 s at 0.5 m/s, plus detection of a stale input: 1.0 s in all);
#   - no contact is ever flagged;
#   - the killed process is respawned and the robot moves again afterwards.
# Then a rogue unsigned RESUME (robot_bridge_sendcmd without --key) during a stop
# leaves the robot at rest. Skips (exit 0, "SKIP: ...") when a binary is missing.
set -euo pipefail
BIN=${SSM_BIN:?set SSM_BIN to build/bin}
SRC=${SSM_SOURCE:?set SSM_SOURCE to the source root}
BUDGET_S=${BUDGET_S:-1.0}
for b in ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_logtool ssm_health_wait robot_bridge_sendcmd; do
  [[ -x $BIN/$b ]] || { echo "SKIP: $b not built"; exit 0; }
done
python3 -c 'import yaml' 2>/dev/null || { echo "SKIP: python3-yaml missing"; exit 0; }
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
work=$(mktemp -d /tmp/ssm_fault_test.XXXXXX)
launch=("$SRC/launch_scripts/ssm_launch")
fail() { echo "FAIL: $*" >&2; exit 1; }

sed -e 's/^duration_s: .*/duration_s: 45/' -e 's/^name: .*/name: fault_injection/' \
  -e "s|model: ../robots/rail7.yaml|model: $SRC/config/robots/rail7.yaml|" \
  -e 's/path: \[{t: 0, x: -1.0, y: 1.5}\]/path: [{t: 0, x: 0.0, y: 4.2}]/' \
  "$SRC/config/scenarios/test_standing.yaml" >"$work/scenario.yaml"
# The mannequin stands far from the rail (4.2 m), so the robot runs freely until a kill.
grep -q "x: 0.0, y: 4.2" "$work/scenario.yaml" || fail "could not move the mannequin away"
# The trial cell with respawn for the pipeline processes.
python3 - "$SRC/launch_scripts/cells/sim_trial.yaml" "$work/cell.yaml" <<'EOF'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
for p in d["processes"]:
    if p["name"] in ("driver_left", "driver_right", "tracker", "bridge", "monitor"):
        p["respawn"] = "always"
        p["respawn_delay_s"] = 0.5
        p["wait_for"] = []
yaml.safe_dump(d, open(sys.argv[2], "w"))
EOF
vars=(--set "SCENARIO=$work/scenario.yaml" --set "OUTDIR=$work" --set "LCM_URL=$LCM_DEFAULT_URL" --set "MODE=dynamic"
      --set "TRACKER=legs" --set "BIN=$BIN" --set "FRAMES=50")
bg=("${launch[@]}" -c "$SRC/launch_scripts/cells/sim_background.yaml" "${vars[@]}")
L=("${launch[@]}" -c "$work/cell.yaml" "${vars[@]}")
cleanup() {
  "${L[@]}" stop >/dev/null 2>&1 || true
  "${bg[@]}" stop >/dev/null 2>&1 || true
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
cd "$SRC"

echo "== background"
"${bg[@]}" start
"${bg[@]}" wait tracker_bg --timeout-s 40 || fail "background not recorded"
"${bg[@]}" stop >/dev/null

echo "== trial with kills"
"${L[@]}" start
sleep 6   # everything up, the robot moving
kills=$work/kills.txt
: >"$kills"
pid_of() { { "${L[@]}" status "$1" --json || true; } | python3 -c 'import json,sys; print(json.load(sys.stdin)[0]["pid"] or "")'; }
for p in driver_left tracker monitor bridge; do
  pid=$(pid_of "$p")
  [[ -n $pid ]] || fail "$p is not running before its kill"
  echo "$p $(date +%s%6N)" >>"$kills"
  kill -9 "$pid"
  echo "killed $p (pid $pid)"
  sleep 7   # respawn, inputs healthy again, the robot resumes
  [[ -n $(pid_of "$p") ]] || fail "$p was not respawned"
done
echo "== rogue unsigned RESUME during a STOP"
"$BIN/robot_bridge_sendcmd" --op stop --rate-hz 50 --duration-s 3 --log-level warn &
stopper=$!
sleep 1
echo "rogue $(date +%s%6N)" >>"$kills"
"$BIN/robot_bridge_sendcmd" --op resume --sender ssm_monitor --rate-hz 50 --duration-s 1.5 --log-level warn
wait "$stopper"
sleep 1
"${L[@]}" stop
"$BIN/ssm_logtool" dump --channel GROUND_TRUTH "$work/trial.lcm" >"$work/truth.jsonl"

python3 - "$work/truth.jsonl" "$kills" "$BUDGET_S" <<'EOF' || fail "robot not at rest in time, a contact, or no resume"
import json, sys
truth = [json.loads(l)["msg"] for l in open(sys.argv[1])]
kills = [l.split() for l in open(sys.argv[2])]
budget_us = float(sys.argv[3]) * 1e6
ok = True
contacts = [g for g in truth if g.get("contact")]
if contacts:
    print(f"contact flagged at {len(contacts)} samples"); ok = False
for name, t in kills:
    t = int(t)
    if name == "rogue":  # at rest during the whole 1.5 s rogue RESUME (after 0.5 s to stop)
        moving = [g for g in truth if t + 500_000 <= g["utime"] <= t + 1_500_000 and g["tcp_speed_m_s"] > 0.01]
        print(f"rogue RESUME: {len(moving)} moving samples while it was sent")
        ok &= not moving
        continue
    before = [g for g in truth if t - 1_000_000 <= g["utime"] < t]
    after = [g for g in truth if t + budget_us <= g["utime"] <= t + budget_us + 1_000_000]
    later = [g for g in truth if t + 2_000_000 <= g["utime"] <= t + 7_000_000]
    was_moving = any(g["tcp_speed_m_s"] > 0.05 for g in before)
    at_rest = bool(after) and all(g["tcp_speed_m_s"] <= 0.01 for g in after)
    resumed = any(g["tcp_speed_m_s"] > 0.05 for g in later)
    rest_t = next((g["utime"] for g in truth if g["utime"] >= t and g["tcp_speed_m_s"] <= 0.01), None)
    print(f"kill {name}: moving before {was_moving}, at rest after {(rest_t - t) / 1e6 if rest_t else None} s "
          f"(budget {budget_us / 1e6} s): {at_rest}, resumed {resumed}")
    ok &= (not was_moving or at_rest) and resumed
sys.exit(0 if ok else 1)
EOF
echo PASS
