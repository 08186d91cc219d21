#!/usr/bin/env bash
# One simulated NIST trial end to end with the real pipeline (the trial that
# runs in CI): launch_scripts/run_trial.sh on
# nist_dynamic_1.0 shortened to its first two approaches (26 s): ssm_sim, two
# scanner_drivers, tracker (legs), robot_bridge, ssm_monitor (dynamic), ssm_logger,
# ssm_report. Expected: the runner exits 0; two close approach events, no failure, no
# contact; the monitor STOPs for the mannequin (an "object" reason) while it is
# still outside the contact threshold, and lets the robot move again (signed
# RESUME or SLOW) after it retreats, so the robot travels.
# Usage: test_trial_nist.sh [MODE [TRACKER]] (default dynamic legs); CI runs it
# once per monitor mode and once with the pcl tracker (tests/integration/CMakeLists.txt).
set -euo pipefail
MODE=${1:-dynamic} TRACKER=${2:-legs}
source "$(dirname "$0")/lib.sh"
need_bins fail ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_report ssm_logtool
make_work ssm_trial_nist

shorten_scenario "$SRC/config/scenarios/nist_dynamic_1.0.yaml" "$work/scenario.yaml" 26 nist_dynamic_1.0_short

cd "$SRC"
echo "== nist_dynamic_1.0 (26 s), mode $MODE, tracker $TRACKER"
launch_scripts/run_trial.sh "$work/scenario.yaml" "$work/out" --bin "$BIN" --mode "$MODE" --tracker "$TRACKER" \
  >"$work/run.log" 2>&1 ||
  { tail -40 "$work/run.log"; fail "run_trial.sh exited $?"; }
[[ -f $work/out/report.json && -f $work/out/trial.lcm ]] || fail "no report.json / trial.lcm"
ls "$work"/out/*.png >/dev/null || fail "no plots"

"$BIN/ssm_logtool" dump "$work/out/trial.lcm" --channel SSM_COMMAND >"$work/commands.jsonl"
"$BIN/ssm_logtool" dump "$work/out/trial.lcm" --channel 'SSM_STATUS|TRACKS' --start 10 --end 11 >"$work/status.jsonl"
python3 - "$work/out/report.json" "$work/commands.jsonl" "$MODE" "$TRACKER" "$work/status.jsonl" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); s = r["summary"]
mode, tracker = sys.argv[3], sys.argv[4]
status = [json.loads(l) for l in open(sys.argv[5])]
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: sys.exit(1)
modes = {m["msg"]["mode"] for m in status if m["channel"] == "SSM_STATUS"}
check(modes == {["static", "dynamic", "directional"].index(mode)}, f"the monitor ran in {mode} mode ({modes})")
names = {m["msg"]["tracker_name"] for m in status if m["channel"] == "TRACKS"}
check(names == {tracker}, f"the {tracker} tracker made the tracks ({names})")
# Two real approaches (to 0.7 m from the rail); the report may also count a short
# event when S grows with the robot's speed as it resumes while the mannequin is
# still within it (d < S in force), so count the close ones.
close = [e for e in r["events"] if e["min_distance_m"] < e["contact_threshold_m"] + 0.5]
check(len(close) == 2, f"two close approach events (got {len(close)} of {s['events']})")
check(s["failures"] == 0 and s["contacts"] == 0, f"no failure, no contact ({s['failures']}, {s['contacts']})")
for e in r["events"]:
    check(e["stopped_before_contact"], f"event at {e['t_start_s']:.1f} s: stopped before contact, "
          f"min distance {e['min_distance_m']:.2f} m")
check(s["robot_travel_m"] > 0.3, f"robot travels between approaches ({s['robot_travel_m']:.2f} m)")
ops = [json.loads(l)["msg"] for l in open(sys.argv[2])]
stop_obj = [i for i, m in enumerate(ops) if m["op"] == 2 and "object" in m["reason"]]
check(len(stop_obj) > 0, "a STOP decided by the tracked mannequin")
later_go = [m for m in ops[stop_obj[0]:] if m["op"] in (0, 1) and m["sender"] == "ssm_monitor" and any(m["auth_tag"])]
check(len(later_go) > 0, "a signed RESUME/SLOW after it")
PY
echo PASS
