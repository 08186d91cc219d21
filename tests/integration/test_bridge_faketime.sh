#!/usr/bin/env bash
# robot_bridge's watchdog runs on the monotonic clock: the host's wall clock
# stepping 10 s back or forward (NTP) while the monitor falls silent neither
# delays nor advances the STOP. Against the simulated controller (ssm_sim,
# test_standing, no humans, real clock) over real TCP and LCM inside the
# test's network namespace; robot_bridge and its monitor stand-in (signed
# RESUMEs from robot_bridge_sendcmd at 20 Hz, one host: one wall clock) run
# under libfaketime with FAKETIME_DONT_FAKE_MONOTONIC=1, their wall clock read
# from a FAKETIME_TIMESTAMP_FILE (FAKETIME_NO_CACHE=1) that starts at "+0".
# Once per direction (-10s, +10s), a fresh cell:
#   the stream runs 3 s; 0.5 s before its end the file becomes the step;
#  (a) the TCP keeps moving until the silence (a wall-clock watchdog would
#      STOP at once on +10s), then comes to rest after the bridge's 0.1 s
#      timeout + reaction + v/a, within 10% (one on the wall clock would wait
#      10 s on -10s);
#  (b) the controller reports PAUSED (ROBOT_CIRCLES motion_state, stamped on
#      the stepped clock) within 0.1 s + round trip (budget 0.25 s) of the
#      silence, and not before;
#  (c) no reconnect (the controller timeout is monotonic too), the bridge's
#      own watchdog tripped, the controller's never fired.
set -euo pipefail
source "$(dirname "$0")/bridge_common.sh"
reaction=$(scenario_number "$SCENARIO" reaction_s)
decel=$(scenario_number "$SCENARIO" decel_m_s2)
timeout_s=0.1   # command_timeout_s of config/robot_bridge/sim.yaml
budget_s=0.25   # timeout + STOP to the controller + its next STATE back, with scheduling slack

LIBFAKETIME=${LIBFAKETIME:-/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1}
[[ -r $LIBFAKETIME ]] || { echo "SKIP: libfaketime not installed ($LIBFAKETIME)"; exit 0; }
clock_file=$work/faketime
faked() {
  # exec: the background job's pid is the program's (stop_cell signals it); always called in a subshell.
  LD_PRELOAD=$LIBFAKETIME FAKETIME_TIMESTAMP_FILE=$clock_file FAKETIME_NO_CACHE=1 FAKETIME_DONT_FAKE_MONOTONIC=1 exec "$@"
}
CLOCK_WRAP=faked
now_us() { date +%s%6N; }

# libfaketime must really step the wall clock (and only it) on this machine.
echo "-10s" >"$clock_file"
faked_s=$(faked date +%s)
real_s=$(date +%s)
(( real_s - faked_s >= 9 && real_s - faked_s <= 11 )) || fail "libfaketime does not fake the clock here (faked $faked_s, real $real_s)"

phase() {  # phase STEP STEP_US
  local step=$1 step_us=$2
  echo "== wall clock step $step while the monitor falls silent"
  echo "+0" >"$clock_file"
  RUN=run_$step_us
  start_cell
  monitor_stream 3
  sleep 2.5
  echo "$step" >"$clock_file"
  local step_real_us
  step_real_us=$(now_us)
  wait_ok monitor "the monitor stream"
  local silent_us=$(( $(last_utime "$work/monitor.out") - step_us ))  # its last command, real clock
  (( silent_us > step_real_us && silent_us < $(now_us) )) ||
    fail "the monitor stand-in's last command ($silent_us) is not after the step ($step_real_us): clock not stepped?"
  sleep 1.0
  stop_cell
  wait_ok sim "ssm_sim"
  wait_ok bridge "robot_bridge"
  python3 "$SRC/tests/integration/bridge_check.py" "$work/$RUN.jsonl" \
    silence "$silent_us" "$reaction" "$decel" "$timeout_s" , \
    paused_after "$silent_us" "$budget_s" "$step_us" $(( step_real_us + 50000 )) , \
    health watchdog_trips 1 , \
    health_max connects 1 , \
    health_max robot_watchdog_stops 0 ssm_sim \
    || fail "step $step: see above"
  grep -q "STOP: watchdog" "$work/bridge.err" || fail "step $step: no watchdog STOP in the bridge log"
}

phase -10s -10000000
phase +10s 10000000
echo PASS
