# robot_bridge against the simulated UR5e controller of ssm_sim (the ur5e_*
# scenarios: RTDE on 30004, dashboard on 29999, the pick-and-place program's
# TCP speed 1.0 m/s). Schema and defaults: robot_bridge/README.md.
# `robot_bridge --config config/robot_bridge/ur5e_sim.yaml --backend ur-rtde --cell SCENARIO`
# takes the robot model from the scenario instead.
robot_bridge:
  backend: ur-rtde
  controller: {host: 127.0.0.1, port: 30004}   # RTDE
  robot_model: ../robots/ur5e.yaml
  ur:
    dashboard_port: 29999
    frequency_hz: 125                   # data packages at 125 Hz (every 4th cycle of the 500 Hz e-Series controller): enough for a 0.1 s data timeout, a quarter of the load on a shared machine
    programmed_speed_m_s: 1.0           # the scenarios' program.tcp_speed_m_s: SLOW's slider = limit / 1.0
    min_slider_fraction: 0.01           # STOP's slider (never 0: a protective stop follows 0 -> non-zero)
    slider_refresh_hz: 25               # the slider again when unchanged, for a program's slider watchdog
    data_timeout_s: 0.1
    stop_reaction_s: 0.5
  signing: {sender: robot_bridge, key_file: ../keys/demo_cell.key}          # ROBOT_STATE, ROBOT_CIRCLES
  command_input: {sender: ssm_monitor, key_files: [../keys/demo_cell.key]}  # SSM_COMMAND: only it may RESUME
  heartbeat_period_s: 0.05
  command_timeout_s: 0.1                # no valid SSM_COMMAND for this long (monotonic clock) -> STOP
  auth: {max_age_s: 0.5, max_skew_s: 0.2}
  restriction_hold_s: 1.0
  velocity_filter: {tau_s: 0.02, max_gap_s: 0.5}
  ack_timeout_s: 0.1
  controller_timeout_s: 0.5
  reconnect: {min_s: 0.1, max_s: 2.0}
  health_rate_hz: 5
