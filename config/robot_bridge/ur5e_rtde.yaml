# robot_bridge against a real Universal Robots UR5e (e-Series) over RTDE and the
# dashboard server (robot_bridge/README.md, "Backend ur-rtde"; docs/robots/ur_rtde.md).
# Set controller.host to the robot's address; the pendant must be in Remote Control.
robot_bridge:
  backend: ur-rtde
  controller: {host: 192.168.0.10, port: 30004}   # RTDE
  robot_model: ../robots/ur5e.yaml                  # its tcp offset must equal the controller's TCP
  signing: {sender: robot_bridge, key_file: ../keys/demo_cell.key}          # ROBOT_STATE, ROBOT_CIRCLES
  command_input: {sender: ssm_monitor, key_files: [../keys/demo_cell.key]}  # SSM_COMMAND: only it may RESUME
  command_timeout_s: 0.1
  controller_timeout_s: 1.0             # connect and RTDE handshake
  reconnect: {min_s: 0.1, max_s: 2.0}
  health_rate_hz: 5
  ur:
    dashboard_port: 29999
    frequency_hz: 500                   # e-Series; 125 on a CB3
    programmed_speed_m_s: 0.25          # the program's TCP speed at slider 100 % (RTDE does not report it)
    min_slider_fraction: 0.01           # STOP's slider (never 0)
    slider_refresh_hz: 25               # the slider written again this often when unchanged (a program's rtde_set_watchdog on it must be slower)
    data_timeout_s: 0.1
    dashboard_timeout_s: 1.0
    stop_reaction_s: 0.5
    model_tolerance: {position_m: 0.01, speed_m_s: 0.05}
