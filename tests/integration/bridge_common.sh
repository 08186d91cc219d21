# Shared by tests/integration/test_bridge_*.sh (sourced, not run): starts
# ssm_logger, ssm_sim (a scenario without humans) and robot_bridge inside the
# test's network namespace; robot_bridge_sendcmd plays the monitor.
BIN=${SSM_BIN:?set SSM_BIN to build/bin}
SRC=${SSM_SOURCE:?set SSM_SOURCE to the source root}
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
SCENARIO=${SCENARIO:-$SRC/config/scenarios/test_standing.yaml}
KEY=$SRC/config/keys/demo_cell.key
work=$(mktemp -d /tmp/ssm_bridge_test.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$work"/*.err; do echo "--- $f" >&2; tail -n 15 "$f" >&2; done
  exit 1
}

# wait_for FILE PATTERN [TIMEOUT_S]
wait_for() {
  local n=$(( ${3:-10} * 20 ))
  for _ in $(seq "$n"); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.05
  done
  fail "'$2' did not appear in $1"
}

start_cell() {
  "$BIN/ssm_logger" -o "$work/run.lcm" 2>"$work/logger.err" &
  logger_pid=$!
  pids+=("$logger_pid")
  wait_for "$work/logger.err" "recording to"
  "$BIN/ssm_sim" --scenario "$SCENARIO" --empty 2>"$work/sim.err" &
  sim_pid=$!
  pids+=("$sim_pid")
  wait_for "$work/sim.err" "listening on"
  "$BIN/robot_bridge" --config "$SRC/config/robot_bridge/sim.yaml" --cell "$SCENARIO" 2>"$work/bridge.err" &
  bridge_pid=$!
  pids+=("$bridge_pid")
  wait_for "$work/bridge.err" "controller HELLO"
}

# monitor_stream DURATION_S: signed RESUME at 20 Hz as the monitor, in the background.
monitor_stream() {
  "$BIN/robot_bridge_sendcmd" --op resume --sender ssm_monitor --key "$KEY" --rate-hz 20 \
    --duration-s "$1" --reason "test monitor" >"$work/monitor.out" 2>"$work/monitor.err" &
  monitor_pid=$!
  pids+=("$monitor_pid")
}

# last_utime FILE: the last_utime_us robot_bridge_sendcmd printed.
last_utime() { sed -n 's/.*last_utime_us=\([0-9]*\).*/\1/p' "$1"; }

# stop_cell: stops bridge, sim and logger; dumps the log to $work/run.jsonl.
stop_cell() {
  kill -INT "$bridge_pid" "$sim_pid" 2>/dev/null || true
  sleep 0.3
  kill -INT "$logger_pid"
  wait "$logger_pid" || fail "ssm_logger exited with $?"
  "$BIN/ssm_logtool" dump "$work/run.lcm" --channel 'GROUND_TRUTH|ROBOT_CIRCLES|HEALTH|SSM_COMMAND' \
    >"$work/run.jsonl" 2>"$work/dump.err" || fail "ssm_logtool dump failed"
}

# scenario_number KEY: a robot number of the scenario (reaction_s, decel_m_s2).
scenario_number() { sed -n "s/^ *$1: *\([0-9.]*\).*/\1/p" "$SCENARIO" | head -n 1; }
