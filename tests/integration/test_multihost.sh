#!/usr/bin/env bash
# Multi-host test (issue 6 item 7): three network namespaces joined by a bridge act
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
BIN=${SSM_BIN:?set SSM_BIN to build/bin}
SRC=${SSM_SOURCE:?set SSM_SOURCE to the source root}
[[ $(id -u) == 0 ]] || { echo "SKIP: needs root for ip netns"; exit 0; }
for b in health_beacon ssm_health_wait; do [[ -x $BIN/$b ]] || { echo "SKIP: $b not built"; exit 0; }; done
python3 -c 'import yaml' 2>/dev/null || { echo "SKIP: python3-yaml missing"; exit 0; }
if [[ ${MULTIHOST_NETWORK_ONLY:-0} != 1 ]]; then
  for b in ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_logtool ssm_report; do
    [[ -x $BIN/$b ]] || { echo "SKIP: $b not built"; exit 0; }
  done
fi
NS=ssmmh$$_
work=$(mktemp -d /tmp/ssm_multihost.XXXXXX)
URL='udpm://239.255.76.67:7667?ttl=1'
bgpids=()
cleanup() {
  for p in "${bgpids[@]}"; do kill "$p" 2>/dev/null || true; done
  [[ -f $work/cell.vars ]] && "$SRC/launch_scripts/ssm_launch" -c "$SRC/launch_scripts/cells/netns_three_machines.yaml" \
      $(cat "$work/cell.vars") stop >/dev/null 2>&1 || true
  for n in 1 2 3 hub; do ip netns del "${NS}$n" 2>/dev/null || true; done
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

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
bgpids+=($!)
ip netns exec "${NS}3" env LCM_DEFAULT_URL="$URL" "$BIN/ssm_health_wait" --process health_beacon --instance m1 \
  --timeout-s 5 || fail "HEALTH from m1 not heard on m3 (multicast with ttl=1 across the bridge)"
echo "HEALTH crosses from m1 to m3"
kill "${bgpids[0]}"; bgpids=()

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
sed -e 's/^duration_s: .*/duration_s: 15/' -e "s|model: ../robots/rail7.yaml|model: $SRC/config/robots/rail7.yaml|" \
  "$SRC/config/scenarios/test_standing.yaml" >"$work/scenario.yaml"
cd "$SRC"
# exec: the background job's pid is the process itself, so that kill stops it.
inns() { local n=$1; shift; exec ip netns exec "${NS}$n" env LCM_DEFAULT_URL="$URL" "$@"; }
inns 1 "$BIN/ssm_sim" --scenario "$work/scenario.yaml" --empty --bind 0.0.0.0 >"$work/bg_sim.log" 2>&1 &
bgpids+=($!)
sleep 1
inns 1 "$BIN/scanner_driver" --id left --host 10.77.0.1 --port 2111 >"$work/bg_left.log" 2>&1 &
bgpids+=($!)
inns 1 "$BIN/scanner_driver" --id right --host 10.77.0.1 --port 2112 >"$work/bg_right.log" 2>&1 &
bgpids+=($!)
timeout 40 ip netns exec "${NS}2" env LCM_DEFAULT_URL="$URL" "$BIN/tracker" --config config/tracker/nist.yaml \
  --cell "$work/scenario.yaml" --record-background "$work/background.yaml" --frames 50 >"$work/bg_tracker.log" 2>&1 \
  || { cat "$work/bg_tracker.log" >&2; fail "background not recorded across machines"; }
for p in "${bgpids[@]}"; do kill "$p" 2>/dev/null || true; done
for p in "${bgpids[@]}"; do wait "$p" 2>/dev/null || true; done
bgpids=()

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
