#!/usr/bin/env bash
# ssm_monitor as a process over real LCM multicast (inside the private network
# namespace ctest gives us, see netns_run.sh), with the shipped nist.yaml in
# static mode and the demo key: monitor_feed publishes a stationary robot
# circle (programmed 0.5 m/s) and a person walking in at 1 m/s to 1 m and back.
# Static S at 0.5 m/s = 2 (0.41 + 0.1) + 0.205 + 0.025 + C 1.15 = 2.40 m, slow
# band down to K_H T_R + C = 1.97 m, so STOP must come at D ~1.9 m, well
# above the contact threshold C_H + C_R = 1.15 m; RESUME once D >= 2.6 m for 1 s.
# Checks: every command signed and verifiable, seq increasing, heartbeat
# liveness, STOP at start-up, RESUME, STOP in time, RESUME again; SIGTERM ->
# a final signed STOP and exit 0; a bad config -> exit 2 naming the key.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_monitor_process
FAIL_TAIL=20

echo "== 1. a bad config is refused with the key path"
sed 's/a_m_s2: 5.0/a_m_s2: -5.0/' "$SRC/config/ssm_monitor/nist.yaml" > "$work/bad.yaml"
set +e
"$BIN/ssm_monitor" --config "$work/bad.yaml" 2>"$work/bad.err"
rc=$?
set -e
[[ $rc == 2 ]] || fail "bad config: exit $rc, want 2"
grep -q "ssm_monitor.a_m_s2" "$work/bad.err" || { cat "$work/bad.err" >&2; fail "bad config: no key path"; }

echo "== 2. monitor + scripted inputs"
start_bg monitor "$BIN/ssm_monitor" --config "$SRC/config/ssm_monitor/nist.yaml" --mode static
sleep 0.3
kill -0 "$monitor_pid" || fail "ssm_monitor died at start"
# The 20 Hz heartbeat is checked exactly in tests/ssm_monitor (ManualClock).
# Here, on a shared 2-core CI machine, a process can lose the CPU for >100 ms:
# the check is liveness (no gap > 300 ms between publish times, >= 18 Hz on
# average); the gaps above 75 ms are printed.
"$BIN/monitor_feed" --key "$SRC/config/keys/demo_cell.key" --seconds 14 --max-gap-ms 300 --min-rate-hz 18 \
  --contact-m 1.15 \
  | tee "$work/feed.out" || fail "monitor_feed checks failed"

echo "== 3. SIGTERM: a last STOP, exit 0"
kill -TERM "$monitor_pid"
wait_ok monitor ssm_monitor
grep -q "shutting down (sent STOP" "$work/monitor.err" || fail "no shutdown STOP"
echo "PASS"
