# robot_bridge against the simulated controller of ssm_sim (robot.port 30002 of
# the reference scenarios). Schema and defaults: robot_bridge/README.md.
# `robot_bridge --config config/robot_bridge/sim.yaml --cell SCENARIO` takes the
# robot model from the scenario instead.
robot_bridge:
  controller: {host: 127.0.0.1, port: 30002}
  robot_model: ../robots/rail7.yaml     # or  cell: ../cells/nist_testbed.yaml (its robot.model)
  signing: {sender: robot_bridge, key_file: ../keys/demo_cell.key}          # ROBOT_STATE, ROBOT_CIRCLES
  command_input: {sender: ssm_monitor, key_files: [../keys/demo_cell.key]}  # SSM_COMMAND: only it may RESUME
  heartbeat_period_s: 0.05              # HB to the controller (its watchdog is 0.2 s)
  command_timeout_s: 0.1                # no valid SSM_COMMAND for this long (monotonic clock) -> STOP
  auth: {max_age_s: 0.5, max_skew_s: 0.2}   # SSM_COMMAND utime window (and monitor clock-skew bound)
  restriction_hold_s: 1.0
  velocity_filter: {tau_s: 0.02, max_gap_s: 0.5}
  ack_timeout_s: 0.1
  controller_timeout_s: 0.5
  reconnect: {min_s: 0.1, max_s: 2.0}
  health_rate_hz: 5
