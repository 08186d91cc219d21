#!/usr/bin/env bash
# SCIP 2.0 end to end over real TCP and LCM multicast (inside the private
# network namespace ctest gives us, see netns_run.sh):
#   1. ssm_sim emulating a UST-10LX (test_standing.yaml with the left scanner
#      speaking scip2 on :10940, 40 Hz, 0.25 deg, 270 deg, 0.02..30 m, no
#      noise, no dropouts) -> scanner_driver --protocol scip2 -> ssm_logger;
#      check_scip2_scans.py: 40 Hz, 1081 beams, consecutive seq, every beam
#      within 1 mm of the hand-computed geometry, HEALTH clean.
#   2. A hostile SCIP server (fake_scip2_server.py): the handshake answered,
#      then valid scan blocks mixed with garbage, bad checksums, a lying
#      count, a device error; the driver publishes exactly the valid scans
#      and HEALTH counts the malformed ones, the garbage bytes and the error.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_scanner_scip2
FAIL_TAIL=20
need_bins fail ssm_sim scanner_driver ssm_logger ssm_logtool
KEY="$SRC/config/keys/demo_cell.key"

# ---- 1. the simulator's UST-10LX
# The sweep over the 1081 steps lasts 1080/1440 x 25 ms = 18.75 ms; the link
# takes the block to leave then, so latency_s 0.01875 makes the stamps exact.
shorten_scenario "$SRC/config/scenarios/test_standing.yaml" "$work/scip2.yaml" 10 test_scip2 \
  's/{id: left, \(.*\)resolution_deg: 0.25,$/{id: left, \1resolution_deg: 0.25, protocol: scip2, range_min_m: 0.02,/' \
  '0,/rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2111, latency_s: 0.2,/s//rate_hz: 40, range_max_m: 30.0, noise_m: 0.0, port: 10940, latency_s: 0.01875,/' \
  '0,/dropout_prob: 0.002}/s//dropout_prob: 0.0}/'
grep -q 'protocol: scip2' "$work/scip2.yaml" && grep -q 'port: 10940' "$work/scip2.yaml" \
  || fail "scenario edit did not apply: $(sed -n '/scanners:/,/protected_area/p' "$work/scip2.yaml")"

cd "$SRC"
start_bg logger "$BIN/ssm_logger" -o "$work/run.lcm" --channels 'SCAN_.*|HEALTH'
wait_for "$work/logger.err" "recording to"
start_bg sim "$BIN/ssm_sim" --scenario "$work/scip2.yaml"
wait_for "$work/sim.err" "serving scip2 on .*:10940"
start_bg left "$BIN/scanner_driver" --id left --host 127.0.0.1 --port 10940 --protocol scip2 --key-file "$KEY"
sleep 6
stop_bg left
sleep 0.3
stop_bg logger
kill -INT "$sim_pid" 2>/dev/null || true
"$BIN/ssm_logtool" info "$work/run.lcm"
"$BIN/ssm_logtool" dump "$work/run.lcm" | python3 "$SRC/tests/integration/check_scip2_scans.py" \
  || fail "SCIP scans do not match the scenario"
stop_all_bg

# ---- 2. a hostile stream
start_bg logger2 "$BIN/ssm_logger" -o "$work/hostile.lcm" --channels 'SCAN_.*|HEALTH'
wait_for "$work/logger2.err" "recording to"
start_bg --out fake python3 "$SRC/tests/integration/fake_scip2_server.py" --port 10941
wait_for "$work/fake.out" "listening"
start_bg left2 "$BIN/scanner_driver" --id left --host 127.0.0.1 --port 10941 --protocol scip2 --key-file "$KEY"
wait_for "$work/fake.out" "done" 15
sleep 1   # at least one HEALTH period after the last block
stop_bg left2
sleep 0.3
stop_bg logger2
"$BIN/ssm_logtool" dump "$work/hostile.lcm" | python3 -c '
import json, sys
valid, malformed, garbage, device_errors = map(int, open(sys.argv[1]).read().split("expect")[1].split()[:4])
scans, health = [], []
for line in sys.stdin:
    ev = json.loads(line)
    if ev["channel"] == "SCAN_left":
        scans.append(ev["msg"])
    elif ev["channel"] == "HEALTH" and ev["msg"]["process"] == "scanner_driver":
        health.append(dict(zip(ev["msg"]["metric_names"], ev["msg"]["metric_values"])))
print(f"hostile: {len(scans)} scans published, want {valid}; last HEALTH {health[-1] if health else None}")
assert len(scans) == valid, (len(scans), valid)
# Every published scan is one of the valid ones: range of beam 0 = 1.000 + its index mm.
for i, m in enumerate(scans):
    assert abs(m["ranges_m"][0] - (1.0 + 0.001 * i)) < 1e-6, (i, m["ranges_m"][0])
    assert m["nranges"] == 1081, m["nranges"]
assert health, "no HEALTH"
last = health[-1]
assert last["malformed_telegrams"] == malformed, (last["malformed_telegrams"], malformed)
assert last["garbage_bytes"] == garbage, (last["garbage_bytes"], garbage)
assert last["device_errors"] == device_errors, (last["device_errors"], device_errors)
print("hostile stream: ok")
' "$work/fake.out" || fail "hostile SCIP stream not handled"
echo PASS
