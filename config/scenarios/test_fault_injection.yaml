# Fault-injection scenario (tests/integration/test_fault_injection.sh): the robot
# shuttles at 0.5 m/s; a mannequin stands 4.2 m from the rail, so the robot runs
# freely while the test kills pipeline processes (sim times 8-40 s). The left
# scanner is unplugged at 44 s for 3 s. At 52 s the mannequin steps to 0.9 m
# from the rail (inside the contact threshold 1.15 m of every TCP position
# near x = 0) and stands there until 62 s, so the monitor keeps the robot
# stopped while the test sends a rogue unsigned RESUME; then it steps back.
name: test_fault_injection
duration_s: 75
seed: 7
cell:
  name: nist_testbed
  objects:
    - {type: circle, x: -2.5, y: 0.0, r: 0.15}   # column
    - {type: circle, x: 2.5, y: 0.0, r: 0.15}    # column
    - {type: circle, x: 0.8, y: 1.5, r: 0.05}    # conveyor legs
    - {type: circle, x: 1.6, y: 1.5, r: 0.05}
    - {type: circle, x: 0.8, y: 2.1, r: 0.05}
    - {type: circle, x: 1.6, y: 2.1, r: 0.05}
  scanners:
    - {id: left, x: -2.3, y: 0.0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2111, latency_s: 0.2,
       dropout_prob: 0.002}
    - {id: right, x: 2.3, y: 0.0, yaw_deg: 180, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2112, latency_s: 0.2,
       dropout_prob: 0.002}
  protected_area: [[-4.5, -4.5], [4.5, -4.5], [4.5, 4.5], [-4.5, 4.5]]
robot:
  model: ../robots/rail7.yaml
  program: {type: shuttle, from: [-1.0, 0.0], to: [1.0, 0.0], speed_m_s: 0.5}
  reaction_s: 0.113
  decel_m_s2: 5.0
  port: 30002
humans:
  - {id: 1, kind: mannequin, leg_radius_m: 0.06, leg_spacing_m: 0.3,
     path: [{t: 0, x: 0.0, y: 4.2}, {t: 52, x: 0.0, y: 4.2}, {t: 54, x: 0.0, y: 0.9},
            {t: 62, x: 0.0, y: 0.9}, {t: 64, x: 0.0, y: 4.2}]}
faults:
  - {type: unplug_scanner, scanner: left, t_s: 44, duration_s: 3}
