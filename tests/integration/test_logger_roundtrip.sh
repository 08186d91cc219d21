#!/usr/bin/env bash
# Logger round trip over real LCM multicast (inside the private network
# namespace ctest gives us, see netns_run.sh):
#   10 000 mixed messages (two 1081-beam scanners at 200 Hz among them)
#   -> ssm_logger records all of them (zero drops)
#   -> ssm_replay plays the file at 10x -> a second ssm_logger records
#      exactly the same payloads in the same order
#   -> lcm-logplayer (the Debian tool) plays our file -> same payloads again.
set -euo pipefail
BIN=${SSM_BIN:?set SSM_BIN to build/bin}
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
work=$(mktemp -d /tmp/ssm_logger_roundtrip.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# start_logger NAME: records everything but the loggers' own HEALTH into $work/NAME.lcm.
start_logger() {
  "$BIN/ssm_logger" -o "$work/$1.lcm" --exclude HEALTH 2>"$work/$1.err" &
  logger_pid=$!
  pids+=("$logger_pid")
  for _ in $(seq 100); do
    grep -q "recording to" "$work/$1.err" && return 0
    sleep 0.05
  done
  cat "$work/$1.err" >&2
  fail "ssm_logger $1 did not start"
}
# stop_logger NAME: SIGINT, wait, expect a clean exit and zero drops.
stop_logger() {
  sleep 0.3  # let the last datagrams arrive
  kill -INT "$logger_pid"
  wait "$logger_pid" || fail "ssm_logger $1 exited with $?"
  grep -q "dropped 0 write errors 0" "$work/$1.err" || { cat "$work/$1.err" >&2; fail "ssm_logger $1 dropped messages"; }
  grep "stopped:" "$work/$1.err"
}
events() { "$BIN/ssm_logtool" info "$1" | awk '/^events:/ {print $2}'; }

echo "== 1. publish 10000 mixed messages, record them"
start_logger first
"$BIN/lcm_stress_publisher" --count 10000
stop_logger first
"$BIN/ssm_logtool" info "$work/first.lcm"
n=$(events "$work/first.lcm")
[[ "$n" == 10000 ]] || fail "first recording has $n events, want 10000"
"$BIN/ssm_logtool" info "$work/first.lcm" | grep -E '^SCAN_A +1010 +200\.00 .* ssm\.laser_scan_t$' >/dev/null \
  || fail "SCAN_A is not 1010 laser scans at 200 Hz"

echo "== 2. replay at 10x, record again"
start_logger second
start=$(date +%s.%N)
"$BIN/ssm_replay" "$work/first.lcm" --speed 10 --exclude HEALTH
end=$(date +%s.%N)
stop_logger second
awk -v s="$start" -v e="$end" 'BEGIN { d = e - s; printf "replay took %.2f s\n", d; exit !(d > 0.3 && d < 3.0) }' \
  || fail "a 5 s log at 10x must take about 0.5 s"
"$BIN/ssm_logtool" digest "$work/first.lcm" >"$work/first.digest"
"$BIN/ssm_logtool" digest "$work/second.lcm" >"$work/second.digest"
cmp "$work/first.digest" "$work/second.digest" || fail "replayed payloads differ from the recorded ones"
echo "replayed payloads identical: $(wc -l <"$work/second.digest") events"

echo "== 3. lcm-logplayer plays our file"
start_logger third
lcm-logplayer --speed 10 "$work/first.lcm" >/dev/null
stop_logger third
"$BIN/ssm_logtool" digest "$work/third.lcm" >"$work/third.digest"
cmp "$work/first.digest" "$work/third.digest" || fail "lcm-logplayer's replay differs from the recording"
echo "lcm-logplayer replay identical: $(wc -l <"$work/third.digest") events"
echo PASS
