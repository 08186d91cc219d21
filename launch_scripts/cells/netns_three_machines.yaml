# Three network namespaces as three "lab machines" (tests/integration/test_multihost.sh
# creates NS1..NS3 joined by a bridge, multicast routed on each veth, ttl=1):
# m1 runs the sim and the scanner drivers, m2 the tracker and the logger, m3 the
# monitor and the bridge. Variables: SCENARIO OUTDIR BIN MODE NS
name: netns_three_machines
lcm_url: udpm://239.255.76.67:7667?ttl=1
run_dir: ${OUTDIR}/processes
bin_dir: ${BIN}
hosts:
  m1: netns ${NS}1        # 10.77.0.1
  m2: netns ${NS}2        # 10.77.0.2
  m3: netns ${NS}3        # 10.77.0.3
processes:
  - {name: logger, host: m2, command: ssm_logger, args: [-o, "${OUTDIR}/trial.lcm"]}
  - name: sim
    host: m1
    command: ssm_sim
    args: [--scenario, "${SCENARIO}", --bind, 0.0.0.0]
    wait_for: [{health: ssm_logger, timeout_s: 15}]
  - name: driver_left
    host: m1
    command: scanner_driver
    args: [--id, left, --host, 10.77.0.1, --port, "2111", --key-file, config/keys/demo_cell.key]
    wait_for: [{tcp: "10.77.0.1:2111", timeout_s: 10}]
  - name: driver_right
    host: m1
    command: scanner_driver
    args: [--id, right, --host, 10.77.0.1, --port, "2112", --key-file, config/keys/demo_cell.key]
    wait_for: [{tcp: "10.77.0.1:2112", timeout_s: 10}]
  - name: tracker
    host: m2
    command: tracker
    args: [--config, config/tracker/nist.yaml, --cell, "${SCENARIO}", --background, "${OUTDIR}/background.yaml"]
    wait_for: [{health: scanner_driver, timeout_s: 15}]
  - name: bridge
    host: m3
    command: robot_bridge
    robot: true
    args: [--config, config/robot_bridge/sim.yaml, --cell, "${SCENARIO}", --controller-host, 10.77.0.1]
    wait_for: [{tcp: "10.77.0.1:30002", timeout_s: 10}]
  - name: monitor
    host: m3
    command: ssm_monitor
    args: [--config, config/ssm_monitor/nist.yaml, --mode, "${MODE}"]
    wait_for: [{health: tracker, timeout_s: 15}, {health: robot_bridge, timeout_s: 15}]
