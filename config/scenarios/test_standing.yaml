# Integration-test scenario: a mannequin standing still at (-1.0, 1.5) (legs at
# (-1.0, 1.35) and (-1.0, 1.65): a human that never moves faces +x), the robot
# shuttling at 0.5 m/s, 12 s. Reference cell geometry.
name: test_standing
duration_s: 12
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
  - {id: 1, kind: mannequin, leg_radius_m: 0.06, leg_spacing_m: 0.3, path: [{t: 0, x: -1.0, y: 1.5}]}
