#!/usr/bin/env bash
# The controller side stops the robot when the bridge falls silent (PROTOCOL.md),
# against the simulated controller over real TCP inside
# the test's network namespace; robot_bridge_sendcmd plays the monitor.
#  (e) robot_bridge frozen (SIGSTOP) while the robot moves -> the controller's
#      watchdog (0.2 s after the last bridge line, which came at most one
#      50 ms heartbeat period before the freeze) stops it: at rest within
#      [0.15, 0.2] s + reaction + v/a (+-10% of the whole) after the freeze;
#  (f) the bridge thawed (SIGCONT) -> it sends a command again (a re-send
#      after its own stall, or its watchdog's STOP and then the RESUME of the
#      monitor's commands queued meanwhile, whichever it handles first): the
#      robot moves again (the controller waits for a new SLOW or RESUME);
#  (g) robot_bridge killed (SIGKILL) -> the connection drops and the
#      controller stops at once: at rest after reaction + v/a (+-10%).
set -euo pipefail
source "$(dirname "$0")/bridge_common.sh"
reaction=$(scenario_number "$SCENARIO" reaction_s)
decel=$(scenario_number "$SCENARIO" decel_m_s2)
now_us() { date +%s%6N; }

start_cell
monitor_stream 8
sleep 2.0
echo "== freeze the bridge"
freeze_us=$(now_us)
kill -STOP "$bridge_pid"
sleep 1.0
kill -CONT "$bridge_pid"
thaw_us=$(now_us)
sleep 1.0
echo "== kill the bridge"
kill_us=$(now_us)
kill -KILL "$bridge_pid"
wait "$bridge_pid" 2>/dev/null || true
sleep 0.6
stop_cell

read -r lo hi <<<"$(python3 -c "
r, a, v = $reaction, $decel, 0.5
t = r + v / a
print((0.15 + t) * 0.9, (0.2 + t) * 1.1)")"
read -r klo khi <<<"$(python3 -c "
r, a, v = $reaction, $decel, 0.5
t = r + v / a
print(t * 0.9, t * 1.1)")"
python3 "$SRC/tests/integration/bridge_check.py" "$work/run.jsonl" \
  rest_between "$freeze_us" "$lo" "$hi" "$decel" , \
  health robot_watchdog_stops 1 ssm_sim , \
  moving $((thaw_us + 300000)) $((kill_us - 50000)) , \
  rest_between "$kill_us" "$klo" "$khi" "$decel" \
  || fail "see above"
echo PASS
