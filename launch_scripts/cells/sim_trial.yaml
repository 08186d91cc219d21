# Launch configuration: one simulated trial on one host (run_trial.sh phase 2),
# inside the private network namespace run_trial.sh creates. Start order is the
# list order: the logger first so that it records everything; the tracker and the
# monitor (LCM subscribers only) before the sim, so that once the scenario's clock
# runs only the drivers and the bridge remain to connect. The monitor fails closed
# (STOP) until its inputs are healthy, so the robot cannot move before.
# No scanner drivers here: run_trial.sh (launch_scripts/trial_cell.py) inserts one
# `driver_<id>` per scanner of the scenario's cell right after `sim`, in a copy in
# OUTDIR/launch/ (a `driver_<id>` already in the file is kept as it is).
# Variables: SCENARIO OUTDIR LCM_URL MODE TRACKER BIN TRACKER_CONFIG MONITOR_CONFIG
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
    args: [--config, "${TRACKER_CONFIG}", --cell, "${SCENARIO}", --impl, "${TRACKER}",
           --background, "${OUTDIR}/background.yaml"]
    wait_for: [{health: ssm_logger, timeout_s: 10}]
  - name: monitor
    command: ssm_monitor
    args: [--config, "${MONITOR_CONFIG}", --mode, "${MODE}"]
    wait_for: [{health: tracker, timeout_s: 10}]
  - name: sim
    command: ssm_sim
    args: [--scenario, "${SCENARIO}"]
    wait_for: [{health: ssm_monitor, timeout_s: 10}]
  - name: bridge
    command: robot_bridge
    robot: true
    args: [--config, config/robot_bridge/sim.yaml, --cell, "${SCENARIO}"]
    wait_for: [{tcp: "127.0.0.1:30002", timeout_s: 10}]
