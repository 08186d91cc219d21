#!/usr/bin/env bash
# robot_bridge fail-safe against the simulated controller (real TCP and LCM
# inside the test's network namespace): ssm_sim (test_standing, no humans) +
# robot_bridge + ssm_logger; robot_bridge_sendcmd plays the monitor.
#  (b) the monitor falls silent -> the bridge sends STOP after its 100 ms
#      timeout; the TCP comes to rest after timeout + reaction + v/a
#      (distance and time within 10%), stopped by the bridge, not by the
#      controller's own 0.2 s watchdog (the bridge keeps heart-beating);
#  (c) an unsigned RESUME claiming to be the monitor is ignored, counted in
#      HEALTH (rejected_unsigned) and logged as "rogue"; the robot stays
#      stopped. A signed one (MessageSigner, the cell key) then moves it again.
set -euo pipefail
source "$(dirname "$0")/bridge_common.sh"
reaction=$(scenario_number "$SCENARIO" reaction_s)
decel=$(scenario_number "$SCENARIO" decel_m_s2)
timeout_s=0.1   # command_timeout_s of config/robot_bridge/sim.yaml

echo "== start the cell, play the monitor for 3 s, then fall silent"
start_cell
monitor_stream 3
wait_ok monitor "the monitor stream"
silent_us=$(last_utime "$work/monitor.out")
sleep 1.0

echo "== unsigned RESUME as ssm_monitor, 10 Hz for 1 s"
"$BIN/robot_bridge_sendcmd" --op resume --sender ssm_monitor --rate-hz 10 --duration-s 1 \
  >"$work/unsigned.out" 2>"$work/unsigned.err"
unsigned_end_us=$(last_utime "$work/unsigned.out")
sleep 0.5
check_end_us=$(( unsigned_end_us + 400000 ))
grep -q "rogue" "$work/bridge.err" || fail "the unsigned RESUMEs were not logged as rogue"

echo "== signed RESUME: it moves again"
monitor_stream 1
wait_ok monitor "the monitor stream"
sleep 0.3
stop_cell

# silence: the TCP keeps its speed through the bridge's timeout and the
# controller's reaction time, then brakes. stays_stopped: while the unsigned
# RESUMEs come. health_max: the controller's own watchdog never fired.
python3 "$SRC/tests/integration/bridge_check.py" "$work/run.jsonl" \
  silence "$silent_us" "$reaction" "$decel" "$timeout_s" , \
  stays_stopped $((silent_us + 500000)) "$check_end_us" , \
  moving $((check_end_us + 200000)) $((check_end_us + 1000000)) , \
  health watchdog_trips 1 , \
  health rejected_unsigned 5 , \
  health_max robot_watchdog_stops 0 ssm_sim \
  || fail "see above"
echo PASS
