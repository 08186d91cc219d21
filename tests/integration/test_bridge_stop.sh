#!/usr/bin/env bash
# robot_bridge against the simulated controller, over real TCP and LCM (inside
# the test's network namespace): ssm_sim (test_standing, no humans) +
# robot_bridge + ssm_logger; robot_bridge_sendcmd plays the monitor with a
# signed RESUME stream at 20 Hz, which keeps the robot shuttling.
#  (d) every ROBOT_CIRCLES tool circle lies within 1 cm of the true TCP
#      (GROUND_TRUTH interpolated at the circle's utime);
#  (a) an unsigned STOP from an operator (anyone may stop the robot) brings
#      the TCP to rest after the scenario's reaction time plus v^2/(2a)
#      braking: distance and time within 10% of that.
set -euo pipefail
source "$(dirname "$0")/bridge_common.sh"
reaction=$(scenario_number "$SCENARIO" reaction_s)
decel=$(scenario_number "$SCENARIO" decel_m_s2)

echo "== start the cell, play the monitor"
start_cell
monitor_stream 6
sleep 2.8   # accelerated (0.1 s) and cruising at 0.5 m/s, mid-rail

echo "== STOP from an operator, unsigned"
"$BIN/robot_bridge_sendcmd" --op stop --sender operator --reason "test stop" >"$work/stop.out" 2>"$work/stop.err"
stop_us=$(last_utime "$work/stop.out")
[[ -n "$stop_us" ]] || fail "robot_bridge_sendcmd printed no utime"
sleep 1.5   # at rest; the operator's restriction (1 s) has expired, the monitor lets it move
wait_ok monitor "the monitor stream"
sleep 0.5
stop_cell

python3 "$SRC/tests/integration/bridge_check.py" "$work/run.jsonl" \
  circles , \
  stop "$stop_us" "$reaction" "$decel" , \
  moving $((stop_us + 1200000)) $((stop_us + 1500000)) , \
  health commands_restriction 1 , \
  health commands_accepted 80 \
  || fail "see above (moving: the robot should move again once the operator's STOP expired)"
echo PASS
