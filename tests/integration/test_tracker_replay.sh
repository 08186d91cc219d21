#!/usr/bin/env bash
# The live tracker over real LCM multicast (inside ctest's private network namespace):
#   scenario_log renders nist_dynamic_1.0 (2 s of empty cell first) into a log
#   -> ssm_replay plays its first 1.5 s -> tracker --record-background records 20 frames, exits 0
#   -> tracker (legs) and tracker --impl pcl --tracks-channel TRACKS_PCL run side by side
#      while ssm_replay plays 2..22 s at 4x and ssm_logger records
#   -> track_compare: MOTA >= 0.9 and MOTP <= 0.10 m for both; FAULT lists once the scans stop.
set -euo pipefail
BIN=${SSM_BIN:?set SSM_BIN to build/bin}
SRC=${SSM_SOURCE:?set SSM_SOURCE to the source root}
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
work=$(mktemp -d /tmp/ssm_tracker_replay.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.err; do echo "== $f" >&2; tail -5 "$f" >&2; done; exit 1; }
wait_for() {  # wait_for FILE TEXT
  for _ in $(seq 200); do grep -q "$2" "$1" 2>/dev/null && return 0; sleep 0.05; done
  fail "no '$2' in $1"
}
cfg="$SRC/config/tracker/nist.yaml"

echo "== 1. render the scenario"
"$BIN/scenario_log" "$SRC/config/scenarios/nist_dynamic_1.0.yaml" --empty-s 2 -o "$work/in.lcm"

echo "== 2. record a background from the empty cell"
"$BIN/tracker" --config "$cfg" --record-background "$work/bg.yaml" --frames 20 2>"$work/rec.err" &
rec=$!
pids+=("$rec")
sleep 0.5
"$BIN/ssm_replay" "$work/in.lcm" --end 1.5 --channels 'SCAN_.*' 2>"$work/replay1.err"
wait "$rec" || fail "tracker --record-background exited with $?"
grep -q "background of 20 frames" "$work/rec.err" || fail "no background written"

echo "== 3. two trackers side by side on the replayed scans"
"$BIN/ssm_logger" -o "$work/out.lcm" --channels 'TRACKS.*|GROUND_TRUTH' 2>"$work/logger.err" &
logger=$!
pids+=("$logger")
wait_for "$work/logger.err" "recording to"
"$BIN/tracker" --config "$cfg" --background "$work/bg.yaml" 2>"$work/legs.err" &
legs=$!
pids+=("$legs")
"$BIN/tracker" --config "$cfg" --background "$work/bg.yaml" --impl pcl --tracks-channel TRACKS_PCL \
  --occlusion-channel OCCLUSION_PCL 2>"$work/pcl.err" &
pcl=$!
pids+=("$pcl")
wait_for "$work/legs.err" "publishing TRACKS"
wait_for "$work/pcl.err" "publishing TRACKS_PCL"
"$BIN/ssm_replay" "$work/in.lcm" --start 2 --end 22 --speed 4 --channels 'SCAN_.*|GROUND_TRUTH' \
  2>"$work/replay2.err"
sleep 0.6   # scans have stopped: the trackers report FAULT
kill -INT "$legs" "$pcl"
wait "$legs" || fail "tracker legs exited with $?"
wait "$pcl" || fail "tracker pcl exited with $?"
sleep 0.2
kill -INT "$logger"
wait "$logger" || true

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
