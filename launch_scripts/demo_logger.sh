#!/usr/bin/env bash
# A small demo of the logger and log tools, inside a private network
# namespace (no multicast leaves the machine):
#   lcm_stress_publisher (every message type at its nominal rate, 2 s)
#   -> ssm_logger -> ssm_logtool info -> ssm_logtool dump (a few lines)
#   -> ssm_replay at 4x of the scans only, renamed, into a second ssm_logger.
# Usage: launch_scripts/demo_logger.sh [OUTDIR]   (default: a new /tmp dir)
# Env: SSM_BIN (default build/bin next to this script's repo).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
BIN=${SSM_BIN:-$here/build/bin}
for b in ssm_logger ssm_replay ssm_logtool lcm_stress_publisher; do
  [[ -x "$BIN/$b" ]] || { echo "missing $BIN/$b: build first (cmake --build build --target $b)" >&2; exit 1; }
done
if [[ "${SSM_IN_NETNS:-}" != 1 ]]; then
  exec "$here/launch_scripts/in_netns.sh" env SSM_BIN="$BIN" "$0" "$@"
fi
out=${1:-$(mktemp -d /tmp/ssm_demo_logger.XXXXXX)}
mkdir -p "$out"
rm -f "$out/demo.lcm" "$out/replayed.lcm"  # the logger itself never overwrites
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'

wait_started() { for _ in $(seq 100); do grep -q "recording to" "$1" && return 0; sleep 0.05; done; cat "$1" >&2; exit 1; }

echo "== record 4000 messages of every type (about 2 s) to $out/demo.lcm"
"$BIN/ssm_logger" -o "$out/demo.lcm" 2>"$out/logger.err" &
logger=$!
wait_started "$out/logger.err"
"$BIN/lcm_stress_publisher" --count 4000
sleep 0.3
kill -TERM "$logger"; wait "$logger"
grep "stopped:" "$out/logger.err"

echo; echo "== ssm_logtool info"
"$BIN/ssm_logtool" info "$out/demo.lcm"

echo; echo "== ssm_logtool dump --channel 'ROBOT_STATE|SSM_COMMAND' (first 3 lines)"
"$BIN/ssm_logtool" dump "$out/demo.lcm" --channel 'ROBOT_STATE|SSM_COMMAND' | head -n 3 || true  # head closes the pipe early

echo; echo "== replay the scans from t=0.5 s to 1.5 s at 4x, SCAN_A renamed SCAN_left"
"$BIN/ssm_logger" -o "$out/replayed.lcm" --channels 'SCAN_.*' 2>"$out/logger2.err" &
logger=$!
wait_started "$out/logger2.err"
"$BIN/ssm_replay" "$out/demo.lcm" --speed 4 --start 0.5 --end 1.5 --channels 'SCAN_.*' --remap SCAN_A=SCAN_left
sleep 0.3
kill -INT "$logger"; wait "$logger"
"$BIN/ssm_logtool" info "$out/replayed.lcm"
echo; echo "logs in $out (open them with lcm-logplayer, or lcm-spy: see logger/README.md)"
