#!/usr/bin/env bash
# CoLa-B end to end over real TCP and LCM multicast (inside the private
# network namespace ctest gives us, see netns_run.sh):
#  1. ssm_sim serving CoLa-B (a TiM571-like left scanner, 811 beams at 1/3
#     deg, 15 Hz; an LMS1xx-like right one, 1081 beams, 25 Hz; no noise, no
#     dropouts) -> two `scanner_driver --protocol cola-b` -> ssm_logger;
#     check_cola_b_scans.py checks every beam of every scan within 1 mm of the
#     ray-cast geometry and the drivers' HEALTH;
#  2. a hostile CoLa-B scanner (fake_cola_b_server.py) sends valid frames
#     mixed with garbage, bad checksums, wrong lengths, a lying beam count and
#     byte-by-byte splits -> exactly the valid scans are published (by seq)
#     and HEALTH counts exactly the malformed frames.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
need_python_yaml
make_work ssm_scanner_cola_b
FAIL_TAIL=20
cd "$SRC"

echo "== 1. ssm_sim in CoLa-B -> scanner_driver --protocol cola-b -> ssm_logger"
# test_standing.yaml's cell and mannequin, both scanners CoLa-B and exact.
cat >"$work/cola_b.yaml" <<YAML
name: test_cola_b
duration_s: 8
seed: 7
cell:
  name: nist_testbed_cola_b
  objects:
    - {type: circle, x: -2.5, y: 0.0, r: 0.15}
    - {type: circle, x: 2.5, y: 0.0, r: 0.15}
    - {type: circle, x: 0.8, y: 1.5, r: 0.05}
    - {type: circle, x: 1.6, y: 1.5, r: 0.05}
    - {type: circle, x: 0.8, y: 2.1, r: 0.05}
    - {type: circle, x: 1.6, y: 2.1, r: 0.05}
  scanners:
    - {id: left, x: -2.3, y: 0.0, yaw_deg: 0, start_deg: -135, end_deg: 135,
       resolution_deg: 0.3333333333333333, rate_hz: 15, range_min_m: 0.05, range_max_m: 25.0,
       noise_m: 0, dropout_prob: 0, port: 2111, latency_s: 0.05, protocol: cola-b}
    - {id: right, x: 2.3, y: 0.0, yaw_deg: 180, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0, dropout_prob: 0, port: 2112, latency_s: 0.05,
       protocol: cola-b}
  protected_area: [[-4.5, -4.5], [4.5, -4.5], [4.5, 4.5], [-4.5, 4.5]]
robot:
  model: $SRC/config/robots/rail7.yaml
  program: {type: shuttle, from: [-1.0, 0.0], to: [1.0, 0.0], speed_m_s: 0.5}
  reaction_s: 0.113
  decel_m_s2: 5.0
  port: 30002
humans:
  - {id: 1, kind: mannequin, leg_radius_m: 0.06, leg_spacing_m: 0.3, path: [{t: 0, x: -1.0, y: 1.5}]}
YAML
start_bg logger "$BIN/ssm_logger" -o "$work/run.lcm" --channels 'SCAN_.*|HEALTH'
wait_for "$work/logger.err" "recording to"
start_bg sim "$BIN/ssm_sim" --scenario "$work/cola_b.yaml"
wait_for "$work/sim.err" "serving cola-b on .*:2112"
for side in left:2111 right:2112; do
  start_bg "${side%:*}" "$BIN/scanner_driver" --id "${side%:*}" --protocol cola-b --host 127.0.0.1 \
    --port "${side#*:}" --key-file "$SRC/config/keys/demo_cell.key"
done
sleep 5
stop_bg left right
sleep 0.3
stop_bg logger
kill -INT "$sim_pid" 2>/dev/null || true
"$BIN/ssm_logtool" dump "$work/run.lcm" | python3 "$SRC/tests/integration/check_cola_b_scans.py" "$work/cola_b.yaml" \
  || fail "CoLa-B scans do not match the geometry"

echo "== 2. hostile CoLa-B scanner"
start_bg logger2 "$BIN/ssm_logger" -o "$work/fake.lcm" --channels 'SCAN_fake|HEALTH'
wait_for "$work/logger2.err" "recording to"
start_bg --out fake python3 "$SRC/tests/integration/fake_cola_b_server.py" 2190 "$work/summary.json"
wait_for "$work/fake.out" listening
start_bg driver "$BIN/scanner_driver" --id fake --protocol cola-b --host 127.0.0.1 --port 2190 \
  --key-file "$SRC/config/keys/demo_cell.key"
wait_ok fake "the fake CoLa-B server"
sleep 0.6  # at least two HEALTH periods after the last byte
stop_bg driver
sleep 0.2
stop_bg logger2
"$BIN/ssm_logtool" dump "$work/fake.lcm" \
  | python3 "$SRC/tests/integration/check_cola_b_scans.py" --hostile "$work/summary.json" \
  || fail "the driver did not publish exactly the valid CoLa-B scans"
echo PASS
