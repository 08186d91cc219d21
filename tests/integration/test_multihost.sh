#!/usr/bin/env bash
# Multi-host test: three network namespaces joined by a bridge act
# as three lab machines, LCM multicast with ttl=1 between them:
#   m1 (10.77.0.1): ssm_sim --bind 0.0.0.0, both scanner_drivers
#   m2 (10.77.0.2): tracker, ssm_logger
#   m3 (10.77.0.3): ssm_monitor, robot_bridge
# started by ssm_launch with the netns transport (launch_scripts/cells/
# netns_three_machines.yaml). First HEALTH must cross from m1 to m3 (health_beacon);
# then the trial must pass (ssm_report exit 0) and the log written on m2 must hold
# every channel. Needs root (ip netns). Skips cleanly when a binary is missing;
# MULTIHOST_NETWORK_ONLY=1 runs only the network part.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
[[ $(id -u) == 0 ]] || { echo "SKIP: needs root for ip netns"; exit 0; }
need_bins skip health_beacon ssm_health_wait
need_python_yaml
if [[ ${MULTIHOST_NETWORK_ONLY:-0} != 1 ]]; then
  need_bins skip ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_logtool ssm_report
fi
NS=ssmmh$$_
make_work ssm_multihost
URL='udpm://239.255.76.67:7667?ttl=1'
cleanup_hook() {
  [[ -f $work/cell.vars ]] && "$SRC/launch_scripts/ssm_launch" -c "$SRC/launch_scripts/cells/netns_three_machines.yaml" \
      $(cat "$work/cell.vars") stop >/dev/null 2>&1 || true
  for n in 1 2 3 hub; do ip netns del "${NS}$n" 2>/dev/null || true; done
}

echo "== three machines on one switch"
ip netns add "${NS}hub"
ip -n "${NS}hub" link add br0 type bridge
ip -n "${NS}hub" link set br0 type bridge mcast_snooping 0
ip -n "${NS}hub" link set br0 up
for n in 1 2 3; do
  ip netns add "${NS}$n"
  ip link add "eth0" netns "${NS}$n" type veth peer name "port$n" netns "${NS}hub"
  ip -n "${NS}hub" link set "port$n" master br0 up
  ip -n "${NS}$n" addr add "10.77.0.$n/24" dev eth0
  ip -n "${NS}$n" link set lo up
  ip -n "${NS}$n" link set eth0 up
  ip -n "${NS}$n" link set eth0 multicast on
  ip -n "${NS}$n" route add 224.0.0.0/4 dev eth0
done
ip netns exec "${NS}1" env LCM_DEFAULT_URL="$URL" "$BIN/health_beacon" --name m1 --rate 10 --log-level warn &
pids+=($!)
ip netns exec "${NS}3" env LCM_DEFAULT_URL="$URL" "$BIN/ssm_health_wait" --process health_beacon --instance m1 \
  --timeout-s 5 || fail "HEALTH from m1 not heard on m3 (multicast with ttl=1 across the bridge)"
echo "HEALTH crosses from m1 to m3"
stop_all_bg

echo "== ssm_launch with the netns transport"
cat >"$work/beacons.yaml" <<EOF2
name: mh_beacons
lcm_url: "$URL"
run_dir: $work/beacons
bin_dir: $BIN
hosts: {m1: "netns ${NS}1", m3: "netns ${NS}3"}
processes:
  - {name: b1, host: m1, command: health_beacon, args: [--name, b1]}
  - {name: b3, host: m3, command: health_beacon, args: [--name, b3], wait_for: [{health: b1, instance: b1, timeout_s: 10}]}
EOF2
BL=("$SRC/launch_scripts/ssm_launch" -c "$work/beacons.yaml")
"${BL[@]}" start || fail "beacons did not start across namespaces"
sleep 1.5
"${BL[@]}" status || fail "beacons not running"
"${BL[@]}" stop
{ "${BL[@]}" status --json || true; } | python3 -c 'import json,sys; sys.exit(any(r["running"] for r in json.load(sys.stdin)))' \
  || fail "beacons still running after stop"
[[ ${MULTIHOST_NETWORK_ONLY:-0} == 1 ]] && { echo PASS; exit 0; }

echo "== background (m1: sim --empty + drivers, m2: tracker --record-background)"
shorten_scenario "$SRC/config/scenarios/test_standing.yaml" "$work/scenario.yaml" 15
cd "$SRC"
# exec: the background job's pid is the process itself, so that kill stops it.
inns() { local n=$1; shift; exec ip netns exec "${NS}$n" env LCM_DEFAULT_URL="$URL" "$@"; }
inns 1 "$BIN/ssm_sim" --scenario "$work/scenario.yaml" --empty --bind 0.0.0.0 >"$work/bg_sim.log" 2>&1 &
pids+=($!)
sleep 1
inns 1 "$BIN/scanner_driver" --id left --host 10.77.0.1 --port 2111 --key-file config/keys/demo_cell.key >"$work/bg_left.log" 2>&1 &
pids+=($!)
inns 1 "$BIN/scanner_driver" --id right --host 10.77.0.1 --port 2112 --key-file config/keys/demo_cell.key >"$work/bg_right.log" 2>&1 &
pids+=($!)
timeout 40 ip netns exec "${NS}2" env LCM_DEFAULT_URL="$URL" "$BIN/tracker" --config config/tracker/nist.yaml \
  --cell "$work/scenario.yaml" --record-background "$work/background.yaml" --frames 50 >"$work/bg_tracker.log" 2>&1 \
  || { cat "$work/bg_tracker.log" >&2; fail "background not recorded across machines"; }
stop_all_bg

echo "== trial across the three machines"
echo "--set SCENARIO=$work/scenario.yaml --set OUTDIR=$work --set BIN=$BIN --set MODE=dynamic --set NS=$NS" >"$work/cell.vars"
L=("$SRC/launch_scripts/ssm_launch" -c "$SRC/launch_scripts/cells/netns_three_machines.yaml" $(cat "$work/cell.vars"))
"${L[@]}" start || fail "the cell did not start"
sleep 13
"${L[@]}" stop
if grep -l "ended: exit [1-9]" "$work"/processes/*.log; then fail "a process of the cell crashed (logs above)"; fi
"$BIN/ssm_logtool" info "$work/trial.lcm" | tee "$work/info.txt"
for ch in SCAN_left SCAN_right TRACKS OCCLUSION ROBOT_STATE ROBOT_CIRCLES SSM_COMMAND SSM_STATUS GROUND_TRUTH HEALTH; do
  grep -qE "^$ch " "$work/info.txt" || fail "channel $ch missing from the log recorded on m2"
done
"$BIN/ssm_report" "$work/trial.lcm" --out "$work/report" || fail "the trial failed (ssm_report exit $?)"
echo PASS
