# Shared by tests/integration/test_bridge_*.sh (sourced, not run): starts
# ssm_logger, ssm_sim (a scenario without humans) and robot_bridge inside the
# test's network namespace; robot_bridge_sendcmd plays the monitor.
# Sources lib.sh (BIN, SRC, work, pids, fail, wait_for, start_bg, ...).
# RUN: the log's name (default run: $work/run.lcm, dumped to $work/run.jsonl).
# CLOCK_WRAP: an optional command (a shell function) that robot_bridge and the
# monitor stand-in run under, e.g. libfaketime in test_bridge_faketime.sh.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
SCENARIO=${SCENARIO:-$SRC/config/scenarios/test_standing.yaml}
KEY=$SRC/config/keys/demo_cell.key
make_work ssm_bridge_test

start_cell() {
  start_bg logger "$BIN/ssm_logger" -o "$work/${RUN:-run}.lcm"
  wait_for "$work/logger.err" "recording to"
  start_bg sim "$BIN/ssm_sim" --scenario "$SCENARIO" --empty
  wait_for "$work/sim.err" "listening on"
  start_bg bridge ${CLOCK_WRAP:-} "$BIN/robot_bridge" --config "$SRC/config/robot_bridge/sim.yaml" --cell "$SCENARIO"
  wait_for "$work/bridge.err" "controller HELLO"
}

# monitor_stream DURATION_S: signed RESUME at 20 Hz as the monitor, in the
# background (monitor_pid; output in $work/monitor.out).
monitor_stream() {
  start_bg --out monitor ${CLOCK_WRAP:-} "$BIN/robot_bridge_sendcmd" --op resume --sender ssm_monitor --key "$KEY" --rate-hz 20 \
    --duration-s "$1" --reason "test monitor"
}

# last_utime FILE: the last_utime_us robot_bridge_sendcmd printed.
last_utime() { sed -n 's/.*last_utime_us=\([0-9]*\).*/\1/p' "$1"; }

# stop_cell: stops bridge, sim and logger; dumps the log to $work/$RUN.jsonl.
stop_cell() {
  kill -INT "$bridge_pid" "$sim_pid" 2>/dev/null || true
  sleep 0.3
  stop_bg logger
  "$BIN/ssm_logtool" dump "$work/${RUN:-run}.lcm" --channel 'GROUND_TRUTH|ROBOT_CIRCLES|HEALTH|SSM_COMMAND' \
    >"$work/${RUN:-run}.jsonl" 2>"$work/dump.err" || fail "ssm_logtool dump failed"
}
