#!/usr/bin/env bash
# Rogue traffic on the safety inputs during a NIST trial (docs/authentication.md).
# Two shortened nist_static_1.0 trials (26 s, two approaches each) with the real
# pipeline, in this test's private network namespace:
#
# Times count from the monitor's first SSM_COMMAND (the trial's start).
# Trial 1, an outsider (rogue_publisher) at 200 Hz, each message stamped 30 ms
# ahead, unsigned / signed with a wrong key / validly signed under another name:
#   6-10 s   "nobody here" on TRACKS and an empty OCCLUSION
#   12-16 s  an empty room on SCAN_left
#   18-22 s  ROBOT_CIRCLES with the robot 100 m away
# Trial 2, nothing malicious but everything wrong:
#   6-14 s     8 s of trial 1's log replayed into the live cell (ssm_replay,
#              recorded bytes unchanged: old sequence numbers and times)
#   17-21 s    a second, legitimately keyed tracker on TRACKS (same config, so
#              the same sender name: its sequence interleaves with the first's)
#
# Expected (tests/integration/rogue_check.py): zero failed approach events and
# zero contacts (ssm_report); in every attack window the monitor commands STOP
# with a reason naming the attacked channel (the tracker's fault reason for the
# scans; "rogue" for the replay, which attacks every channel at once; the two
# processes for the second tracker) from 0.1 s after the first rogue message to
# the end of the window, and the robot is at rest from 0.5 s after it; HEALTH
# of each consumer (monitor, tracker for the scans, bridge for the replayed
# commands) counts the rejections by reason; SSM_STATUS names the channel
# under attack.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
need_bins fail ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_report ssm_logtool \
  ssm_replay rogue_publisher
need_python_yaml
make_work ssm_rogue_inputs
export LCM_DEFAULT_URL=$LOCAL_LCM_URL

key=$SRC/config/keys/demo_cell.key
wrong=$work/wrong.key
printf '%s\n' 00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff >"$wrong"
chmod 600 "$wrong"
shorten_scenario "$SRC/config/scenarios/nist_static_1.0.yaml" "$work/scenario.yaml" 26 nist_static_1.0_rogue

run_trial() {  # OUTDIR
  (cd "$SRC" && launch_scripts/run_trial.sh "$work/scenario.yaml" "$1" --bin "$BIN" --mode static) \
    >"$work/$(basename "$1").run.log" 2>&1
}
# Attack times count from the monitor's first SSM_COMMAND: only the trial phase
# has a monitor (the background phase's simulator also publishes GROUND_TRUTH,
# and on a loaded machine that phase and the trial's start-up can outlast the
# first 6 s, so the attack began before the monitor existed).
rogue() {  # NAME ATTACK START END
  start_bg --out "$1" "$BIN/rogue_publisher" --attack "$2" --key-file "$key" --wrong-key-file "$wrong" --after-channel SSM_COMMAND \
    --start-s "$3" --end-s "$4"
}
dump() {  # OUT LOG
  "$BIN/ssm_logtool" dump "$2" --channel 'SSM_COMMAND|SSM_STATUS|GROUND_TRUTH|HEALTH|TRACKS|OCCLUSION|SCAN_left|ROBOT_CIRCLES' \
    --exclude 'SCAN_right' >"$1" || fail "cannot dump $2"
}

echo "== trial 1: forged TRACKS/OCCLUSION, SCAN_left, ROBOT_CIRCLES"
rogue rogue_tracks tracks 6 10
rogue rogue_scan scan 12 16
rogue rogue_robot robot 18 22
trial_rc=0
run_trial "$work/t1" || trial_rc=$?
stop_all_bg
[[ -f $work/t1/report.json ]] || { tail -30 "$work/t1.run.log"; fail "trial 1: no report (run_trial.sh exited $trial_rc)"; }
grep -q "attack starts" "$work/rogue_tracks.out" || fail "the tracks attack never started"
dump "$work/t1.jsonl" "$work/t1/trial.lcm"
python3 "$SRC/tests/integration/rogue_check.py" "$work/t1/report.json" "$work/t1.jsonl" \
  forged:TRACKS:TRACKS forged:SCAN_left:SCAN_left forged:ROBOT_CIRCLES:ROBOT_CIRCLES ||
  fail "trial 1 checks"
[[ $trial_rc == 0 ]] || fail "trial 1: run_trial.sh exited $trial_rc"

echo "== trial 2: trial 1's log replayed into the live cell; a second keyed tracker"
# The replay starts 6 s into the cell and plays the safety channels of trial 1
# as they were recorded. rogue_publisher with --start-s = --end-s publishes
# nothing: it only waits for the cell to start, plus that time.
(
  "$BIN/rogue_publisher" --attack robot --key-file "$key" --wrong-key-file "$wrong" --after-channel SSM_COMMAND --start-s 6 --end-s 6 >/dev/null &&
    exec "$BIN/ssm_replay" "$work/t1/trial.lcm" --start 8 --end 16 \
      --channels 'TRACKS|OCCLUSION|SCAN_left|SCAN_right|ROBOT_CIRCLES|ROBOT_STATE|SSM_COMMAND'
) >"$work/replay.out" 2>"$work/replay.err" &
pids+=($!)
(
  "$BIN/rogue_publisher" --attack robot --key-file "$key" --wrong-key-file "$wrong" --after-channel SSM_COMMAND --start-s 17 --end-s 17 >/dev/null &&
    exec timeout -s INT 4 "$BIN/tracker" --config "$SRC/config/tracker/nist.yaml" --cell "$work/scenario.yaml" \
      --background "$work/t2/background.yaml"
) >"$work/tracker2.out" 2>"$work/tracker2.err" &
pids+=($!)
trial_rc=0
run_trial "$work/t2" || trial_rc=$?
stop_all_bg
[[ -f $work/t2/report.json ]] || { tail -30 "$work/t2.run.log"; fail "trial 2: no report (run_trial.sh exited $trial_rc)"; }
grep -q "TRACKS" "$work/tracker2.err" || { tail -5 "$work/tracker2.err"; fail "the second tracker did not run"; }
dump "$work/t2.jsonl" "$work/t2/trial.lcm"
python3 "$SRC/tests/integration/rogue_check.py" "$work/t2/report.json" "$work/t2.jsonl" \
  replayed:TRACKS:rogue replayed:SCAN_left:rogue replayed:ROBOT_CIRCLES:rogue replayed:SSM_COMMAND:rogue \
  "second:TRACKS:two processes named 'tracker'" || fail "trial 2 checks"
[[ $trial_rc == 0 ]] || fail "trial 2: run_trial.sh exited $trial_rc"
echo PASS
