#!/usr/bin/env bash
# The tracker's host clock 0.3 s ahead, then 0.3 s behind (docs/time.md), in a
# whole simulated cell (run_trial.sh on nist_static_1.0 shortened to 12 s, the
# trial's launch file with the tracker under libfaketime: only its wall clock
# is off, FAKETIME_DONT_FAKE_MONOTONIC=1, as on a real host).
#   ahead:  the tracker moves the scans' stamps onto its clock, so its TRACKS
#           look 0.3 s younger than they are to the monitor: the monitor must
#           stop and name the clock skew of sender 'tracker'.
#   behind: the drivers look 0.3 s ahead to the tracker, which faults every
#           TRACKS list naming the scanner's clock skew; the monitor stops on it.
# Either way stale tracks are never taken as fresh: every monitor command from
# 2 s into the cell to the simulator's end is a STOP naming the clock skew,
# the robot is at rest.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
need_bins fail ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_report ssm_logtool
need_python_yaml
lib=/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1
[[ -f $lib ]] || fail "libfaketime missing (apt-get install faketime)"
make_work ssm_tracker_clock_skew
shorten_scenario "$SRC/config/scenarios/nist_static_1.0.yaml" "$work/scenario.yaml" 12 nist_static_1.0_skew

for offset in +0.3 -0.3; do
  echo "== the tracker's clock $offset s"
  out=$work/t$offset
  python3 - "$SRC/launch_scripts/cells/sim_trial.yaml" "$work/launch$offset.yaml" "$lib" "$offset" <<'PY'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
for p in d["processes"]:
    if p["name"] == "tracker":
        p["env"] = {"LD_PRELOAD": sys.argv[3], "FAKETIME": sys.argv[4], "FAKETIME_DONT_FAKE_MONOTONIC": "1"}
yaml.safe_dump(d, open(sys.argv[2], "w"), sort_keys=False)
PY
  rc=0
  (cd "$SRC" && launch_scripts/run_trial.sh "$work/scenario.yaml" "$out" --bin "$BIN" --mode static \
     --launch "$work/launch$offset.yaml") >"$work/run$offset.log" 2>&1 || rc=$?
  [[ -f $out/trial.lcm ]] || { tail -20 "$work/run$offset.log"; fail "no trial log (run_trial.sh exited $rc)"; }
  "$BIN/ssm_logtool" dump "$out/trial.lcm" --channel 'SSM_COMMAND|GROUND_TRUTH|HEALTH' >"$work/t$offset.jsonl"
  if [[ $offset == +* ]]; then needle="clock skew: sender 'tracker' on TRACKS"; else needle="clock skew: sender 'scanner_"; fi
  python3 - "$work/t$offset.jsonl" "$needle" <<'PY' || fail "clock $offset s checks"
import json, sys
events = [json.loads(l) for l in open(sys.argv[1])]
needle = sys.argv[2]
gt = [e for e in events if e["channel"] == "GROUND_TRUTH"]
t0 = gt[0]["utime"]  # the cell's start
t_end = gt[-1]["utime"]  # its end: then the scans stop, and silence (not skew) is the reason
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok: sys.exit(1)
cmds = [e["msg"] for e in events if e["channel"] == "SSM_COMMAND" and e["msg"]["sender"] == "ssm_monitor"
        and t0 + 2_000_000 < e["utime"] <= t_end and "shutting down" not in e["msg"]["reason"]]
check(len(cmds) > 50, f"{len(cmds)} monitor commands from 2 s into the cell to its end")
bad = [m for m in cmds if m["op"] != 2 or needle not in m["reason"]]
check(not bad, f"every one STOP naming \"{needle}\"" + (f" (an exception: {bad[0]['reason']})" if bad else
      f" ({cmds[-1]['reason'][:120]})"))
moving = [e for e in gt if e["utime"] > t0 + 2_000_000 and e["msg"]["tcp_speed_m_s"] > 0.01]
check(not moving, "the robot at rest")
PY
done
echo PASS
