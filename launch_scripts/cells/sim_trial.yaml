# Launch configuration: one simulated trial on one host (run_trial.sh phase 2),
# inside the private network namespace run_trial.sh creates. Start order is the
# list order: the logger first so that it records everything; the tracker and the
# monitor (LCM subscribers only) before the sim, so that once the scenario's clock
# runs only the drivers and the bridge remain to connect. The monitor fails closed
# (STOP) until its inputs are healthy, so the robot cannot move before.
# Variables: SCENARIO OUTDIR LCM_URL MODE TRACKER BIN
name: trial
run_dir: ${OUTDIR}/processes/trial
lcm_url: ${LCM_URL}
bin_dir: ${BIN}
hosts:
  local: local
processes:
  - name: logger
    command: ssm_logger
    args: [-o, "${OUTDIR}/trial.lcm"]
  - name: tracker
    command: tracker
    args: [--config, config/tracker/nist.yaml, --cell, "${SCENARIO}", --impl, "${TRACKER}",
           --background, "${OUTDIR}/background.yaml"]
    wait_for: [{health: ssm_logger, timeout_s: 10}]
  - name: monitor
    command: ssm_monitor
    args: [--config, config/ssm_monitor/nist.yaml, --mode, "${MODE}"]
    wait_for: [{health: tracker, timeout_s: 10}]
  - name: sim
    command: ssm_sim
    args: [--scenario, "${SCENARIO}"]
    wait_for: [{health: ssm_monitor, timeout_s: 10}]
  - name: driver_left
    command: scanner_driver
    args: [--id, left, --host, 127.0.0.1, --port, "2111", --key-file, config/keys/demo_cell.key]
    wait_for: [{tcp: "127.0.0.1:2111", timeout_s: 10}]
  - name: driver_right
    command: scanner_driver
    args: [--id, right, --host, 127.0.0.1, --port, "2112", --key-file, config/keys/demo_cell.key]
    wait_for: [{tcp: "127.0.0.1:2112", timeout_s: 10}]
  - name: bridge
    command: robot_bridge
    robot: true
    args: [--config, config/robot_bridge/sim.yaml, --cell, "${SCENARIO}"]
    wait_for: [{tcp: "127.0.0.1:30002", timeout_s: 10}]
