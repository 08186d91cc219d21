#!/usr/bin/env bash
# Device layer end to end over real TCP and LCM multicast (inside the private
# network namespace ctest gives us, see netns_run.sh):
#   ssm_sim (config/scenarios/test_standing.yaml: a mannequin standing at
#   (-1.0, 1.5)) -> two scanner_drivers (left :2111, right :2112) -> ssm_logger
# for ~8 s; then check_standing_scans.py checks from the log: 25 Hz per
# scanner, 1081 beams, consecutive seq, utime = measurement time (latency_s
# 0.2 s taken out), the legs at the hand-computed ranges (3 noise sigmas) and
# bearings, and the drivers' HEALTH.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_scanner_standing
FAIL_TAIL=20

cd "$SRC"
start_bg logger "$BIN/ssm_logger" -o "$work/run.lcm" --channels 'SCAN_.*|HEALTH'
wait_for "$work/logger.err" "recording to"
start_bg sim "$BIN/ssm_sim" --scenario config/scenarios/test_standing.yaml
wait_for "$work/sim.err" "serving cola-a on .*:2112"
start_bg left "$BIN/scanner_driver" --id left --host 127.0.0.1 --port 2111 --key-file "$SRC/config/keys/demo_cell.key"
start_bg right "$BIN/scanner_driver" --id right --host 127.0.0.1 --port 2112 --key-file "$SRC/config/keys/demo_cell.key"
sleep 8
stop_bg left right   # the scanner_drivers
sleep 0.3
stop_bg logger
kill -INT "$sim_pid" 2>/dev/null || true
"$BIN/ssm_logtool" info "$work/run.lcm"
"$BIN/ssm_logtool" dump "$work/run.lcm" | python3 "$SRC/tests/integration/check_standing_scans.py" \
  || fail "scans do not match the scenario"
# Every scan is signed by its driver: sender scanner_<id>, sender_seq rising by 1, a non-zero tag.
"$BIN/ssm_logtool" dump "$work/run.lcm" | python3 -c '
import json, sys
last, n = {}, 0
for line in sys.stdin:
    ev = json.loads(line)
    if not ev["channel"].startswith("SCAN_"):
        continue
    m, n = ev["msg"], n + 1
    sid = m["scanner_id"]
    assert m["sender"] == "scanner_" + sid, (ev["channel"], m["sender"])
    assert any(m["auth_tag"]), (ev["channel"], "unsigned scan")
    if sid in last:
        assert m["sender_seq"] == last[sid] + 1, (sid, last[sid], m["sender_seq"])
    last[sid] = m["sender_seq"]
assert n > 100 and set(last) == {"left", "right"}, (n, last)
print("signed scans:", n)
' || fail "scans not signed by their drivers"
echo PASS
