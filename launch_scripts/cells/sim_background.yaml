# Launch configuration: record the background of the simulated cell (run_trial.sh
# phase 1). The sim plays the scenario's cell without humans; one driver per
# scanner of the cell feeds SCAN_<id> (inserted after `sim` by run_trial.sh, as in
# sim_trial.yaml); the tracker records FRAMES scans per scanner and exits 0.
# Variables: SCENARIO OUTDIR LCM_URL FRAMES BIN TRACKER_CONFIG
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
  - name: tracker_bg
    command: tracker
    health_name: tracker
    args: [--config, "${TRACKER_CONFIG}", --cell, "${SCENARIO}",
           --record-background, "${OUTDIR}/background.yaml", --frames, "${FRAMES}"]
    wait_for: [{health: scanner_driver, timeout_s: 10}]
