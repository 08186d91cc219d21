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
BIN=${SSM_BIN:?set SSM_BIN to build/bin}
SRC=${SSM_SOURCE:?set SSM_SOURCE to the source root}
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
work=$(mktemp -d /tmp/ssm_scanner_standing.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.err; do echo "--- $f"; tail -20 "$f"; done >&2; exit 1; }
wait_for() {  # wait_for FILE PATTERN: up to 5 s
  for _ in $(seq 100); do grep -q "$2" "$1" && return 0; sleep 0.05; done
  fail "'$2' not in $1"
}

cd "$SRC"
"$BIN/ssm_logger" -o "$work/run.lcm" --channels 'SCAN_.*|HEALTH' 2>"$work/logger.err" &
logger_pid=$!; pids+=("$logger_pid")
wait_for "$work/logger.err" "recording to"
"$BIN/ssm_sim" --scenario config/scenarios/test_standing.yaml 2>"$work/sim.err" &
sim_pid=$!; pids+=("$sim_pid")
wait_for "$work/sim.err" "serving CoLa-A on .*:2112"
"$BIN/scanner_driver" --id left --host 127.0.0.1 --port 2111 2>"$work/left.err" &
pids+=($!)
"$BIN/scanner_driver" --id right --host 127.0.0.1 --port 2112 2>"$work/right.err" &
pids+=($!)
sleep 8
kill -INT "${pids[2]}" "${pids[3]}"
wait "${pids[2]}" || fail "scanner_driver left exited with $?"
wait "${pids[3]}" || fail "scanner_driver right exited with $?"
sleep 0.3
kill -INT "$logger_pid"
wait "$logger_pid" || fail "ssm_logger exited with $?"
kill -INT "$sim_pid" 2>/dev/null || true
"$BIN/ssm_logtool" info "$work/run.lcm"
"$BIN/ssm_logtool" dump "$work/run.lcm" | python3 "$SRC/tests/integration/check_standing_scans.py" \
  || fail "scans do not match the scenario"
echo PASS
