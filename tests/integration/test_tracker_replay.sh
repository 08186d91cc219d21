#!/usr/bin/env bash
# The live tracker over real LCM multicast (inside ctest's private network namespace):
#   scenario_log renders nist_dynamic_1.0 (2 s of empty cell first) into a log
#   -> ssm_replay plays its first 1.5 s -> tracker --record-background records 20 frames, exits 0
#   -> tracker (legs) and tracker --impl pcl --tracks-channel TRACKS_PCL run side by side
#      while ssm_replay plays 2..22 s at 4x and ssm_logger records
#   -> track_compare: MOTA >= 0.9 and MOTP <= 0.10 m for both; FAULT lists once the scans stop.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_tracker_replay
FAIL_TAIL=5
cfg="$SRC/config/tracker/nist.yaml"

echo "== 1. render the scenario"
"$BIN/scenario_log" "$SRC/config/scenarios/nist_dynamic_1.0.yaml" --empty-s 2 -o "$work/in.lcm"

echo "== 2. record a background from the empty cell"
start_bg rec "$BIN/tracker" --config "$cfg" --record-background "$work/bg.yaml" --frames 20
sleep 0.5
"$BIN/ssm_replay" "$work/in.lcm" --end 1.5 --channels 'SCAN_.*' 2>"$work/replay1.err"
wait_ok rec "tracker --record-background"
grep -q "background of 20 frames" "$work/rec.err" || fail "no background written"

echo "== 3. two trackers side by side on the replayed scans"
start_bg logger "$BIN/ssm_logger" -o "$work/out.lcm" --channels 'TRACKS.*|GROUND_TRUTH'
wait_for "$work/logger.err" "recording to"
start_bg legs "$BIN/tracker" --config "$cfg" --background "$work/bg.yaml"
start_bg pcl "$BIN/tracker" --config "$cfg" --background "$work/bg.yaml" --impl pcl --tracks-channel TRACKS_PCL \
  --occlusion-channel OCCLUSION_PCL
wait_for "$work/legs.err" "publishing TRACKS"
wait_for "$work/pcl.err" "publishing TRACKS_PCL"
"$BIN/ssm_replay" "$work/in.lcm" --start 2 --end 22 --speed 4 --channels 'SCAN_.*|GROUND_TRUTH' \
  2>"$work/replay2.err"
sleep 0.6   # scans have stopped: the trackers report FAULT
stop_bg legs pcl   # the two trackers
sleep 0.2
kill -INT "$logger_pid"
wait "$logger_pid" || true

echo "== 4. compare"
"$BIN/track_compare" "$work/out.lcm" --truth GROUND_TRUTH --tracks TRACKS,TRACKS_PCL --json "$work/cmp.json" \
  | tee "$work/cmp.txt"
python3 - "$work/cmp.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for ch, name in (("TRACKS", "legs"), ("TRACKS_PCL", "pcl")):
    c = r["channels"][ch]
    assert c["tracker_name"] == name, (ch, c["tracker_name"])
    assert c["frames"] > 300, (ch, "frames", c["frames"])
    assert c["mota"] >= 0.9, (ch, "MOTA", c["mota"])
    assert c["motp_m"] <= 0.10, (ch, "MOTP", c["motp_m"])
    assert c["faults"] > 0, (ch, "no FAULT list after the scans stopped")
print("ok")
PY
