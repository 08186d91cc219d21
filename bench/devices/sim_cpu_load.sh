#!/usr/bin/env bash
# CPU load of the simulated device layer: ssm_sim playing the reference cell
# (config/scenarios/test_standing.yaml: two 1081-beam scanners at 25 Hz, the
# robot controller, GROUND_TRUTH at 100 Hz) with two scanner_drivers
# streaming from it, measured over DURATION_S (default 10) from
# /proc/PID/stat (utime + stime). Runs itself inside a private network
# namespace (tests/integration/netns_run.sh) so no multicast leaves the host.
# Usage: bench/devices/sim_cpu_load.sh [BUILD_DIR]   (default: build)
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build}
BIN=$BUILD/bin
if [[ "${SSM_IN_NETNS:-}" != 1 ]]; then exec "$SRC/tests/integration/netns_run.sh" "$0" "$BUILD"; fi
DURATION_S=${DURATION_S:-10}
export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
cd "$SRC"
log=$(mktemp -d /tmp/ssm_sim_cpu.XXXXXX)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$log"; }
trap cleanup EXIT
# A scenario that outlives the measurement.
sed 's/^duration_s: .*/duration_s: 600/' config/scenarios/test_standing.yaml >"$log/scenario.yaml"
sed -i "s#model: ../robots/rail7.yaml#model: $SRC/config/robots/rail7.yaml#" "$log/scenario.yaml"
"$BIN/ssm_sim" --scenario "$log/scenario.yaml" 2>"$log/sim.err" &
sim=$!; pids+=("$sim")
for _ in $(seq 100); do grep -q "serving cola-a on .*:2112" "$log/sim.err" && break; sleep 0.05; done
"$BIN/scanner_driver" --id left --host 127.0.0.1 --port 2111 2>"$log/left.err" &
left=$!; pids+=("$left")
"$BIN/scanner_driver" --id right --host 127.0.0.1 --port 2112 2>"$log/right.err" &
right=$!; pids+=("$right")
sleep 1  # connected and streaming
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
hz=$(getconf CLK_TCK)
s0=$(ticks "$sim"); l0=$(ticks "$left"); r0=$(ticks "$right"); t0=$(date +%s.%N)
sleep "$DURATION_S"
s1=$(ticks "$sim"); l1=$(ticks "$left"); r1=$(ticks "$right"); t1=$(date +%s.%N)
awk -v s="$((s1 - s0))" -v l="$((l1 - l0))" -v r="$((r1 - r0))" -v hz="$hz" -v t0="$t0" -v t1="$t1" -v n="$(nproc)" 'BEGIN {
  wall = t1 - t0
  printf "wall %.2f s on %d cores\n", wall, n
  printf "ssm_sim               CPU %.3f s = %5.1f %% of one core\n", s / hz, 100 * s / hz / wall
  printf "scanner_driver left   CPU %.3f s = %5.1f %% of one core\n", l / hz, 100 * l / hz / wall
  printf "scanner_driver right  CPU %.3f s = %5.1f %% of one core\n", r / hz, 100 * r / hz / wall
}'
grep -h "connected, streaming" "$log/left.err" "$log/right.err" >/dev/null || { echo "drivers did not connect" >&2; exit 1; }
