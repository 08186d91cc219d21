# Example: the cell on three lab machines (docs/DESIGN.md#scope, docs/DESIGN.md#launch-scripts). Edit users, hosts
# and paths; every machine has the project built at the same path (or set root /
# bin_dir per host). The safety path runs SCHED_FIFO (rt_priority, downstream
# above upstream); the lab user needs an rtprio limit for that
# (/etc/security/limits.conf: `lab - rtprio 50`), or drop those lines. Start from any machine that can ssh to all three without a
# password (ssh-copy-id), e.g.:
#   launch_scripts/ssm_launch -c launch_scripts/cells/lab_three_pcs.yaml start
#   launch_scripts/ssm_launch -c launch_scripts/cells/lab_three_pcs.yaml status --health
#   launch_scripts/ssm_launch -c launch_scripts/cells/lab_three_pcs.yaml stop      # robot first
name: lab_three_pcs
lcm_url: udpm://239.255.76.67:7667?ttl=1       # across machines: ttl=1 (one subnet)
run_dir: /tmp/ssm_cell                          # on each host: pid files and NAME.log
hosts:
  scanners: ssh lab@192.168.10.11               # wired to both scanners
  compute:  ssh lab@192.168.10.12               # tracker, logger
  robot:                                        # wired to the robot controller
    transport: ssh lab@192.168.10.13
    root: /opt/ssm                              # project checkout on that machine
    bin_dir: /opt/ssm/build/bin
processes:
  - name: driver_left
    host: scanners
    command: scanner_driver
    args: [--id, left, --host, 192.168.0.1, --port, "2111", --key-file, config/keys/demo_cell.key]
    respawn: on-failure
    rt_priority: 21
  - name: driver_right
    host: scanners
    command: scanner_driver
    args: [--id, right, --host, 192.168.0.2, --port, "2111", --key-file, config/keys/demo_cell.key]
    respawn: on-failure
    rt_priority: 21
  - name: logger
    host: compute
    command: ssm_logger
    args: [-o, /data/ssm/cell.lcm]
  - name: tracker
    host: compute
    command: tracker
    args: [--config, config/tracker/nist.yaml, --cell, config/cells/nist_testbed.yaml]
    respawn: on-failure
    rt_priority: 22
    wait_for: [{health: scanner_driver, timeout_s: 20}]
  - name: bridge
    host: robot
    command: robot_bridge
    robot: true                                 # stopped first; STOP published before
    args: [--config, config/robot_bridge/sim.yaml, --cell, config/cells/nist_testbed.yaml]
    respawn: on-failure
    rt_priority: 24
  - name: monitor
    host: robot
    command: ssm_monitor
    args: [--config, config/ssm_monitor/nist.yaml, --mode, dynamic]
    respawn: on-failure
    rt_priority: 23
    wait_for: [{health: tracker, timeout_s: 20}, {health: robot_bridge, timeout_s: 20}]
