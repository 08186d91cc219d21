# Launch configuration: record the background of the simulated cell (run_trial.sh
# phase 1). The sim plays the scenario's cell without humans; the two drivers feed
# SCAN_left / SCAN_right; the tracker records FRAMES scans per scanner and exits 0.
# Variables: SCENARIO OUTDIR LCM_URL FRAMES BIN
name: background
run_dir: ${OUTDIR}/processes/background
lcm_url: ${LCM_URL}
bin_dir: ${BIN}
hosts:
  local: local
processes:
  - name: sim
    command: ssm_sim
    args: [--scenario, "${SCENARIO}", --empty]
  - name: driver_left
    command: scanner_driver
    args: [--id, left, --host, 127.0.0.1, --port, "2111", --key-file, config/keys/demo_cell.key]
    wait_for: [{tcp: "127.0.0.1:2111", timeout_s: 10}]
  - name: driver_right
    command: scanner_driver
    args: [--id, right, --host, 127.0.0.1, --port, "2112", --key-file, config/keys/demo_cell.key]
    wait_for: [{tcp: "127.0.0.1:2112", timeout_s: 10}]
  - name: tracker_bg
    command: tracker
    health_name: tracker
    args: [--config, config/tracker/nist.yaml, --cell, "${SCENARIO}",
           --record-background, "${OUTDIR}/background.yaml", --frames, "${FRAMES}"]
    wait_for: [{health: scanner_driver, timeout_s: 10}]
