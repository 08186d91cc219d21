# Integration-test scenario (tests/integration/test_run_trial_three_scanners.sh):
# the NIST testbed geometry watched by three scanners with other names, ports
# and protocols than the reference cell's left/right: `west` and `east` where
# left and right stand, `north` behind the mannequin's start, facing the rail.
# The robot shuttles at 1.0 m/s; the mannequin comes from 4 m to 0.7 m from the
# rail and back once (4 s each way, 2 s pause), 18 s in all.
name: test_three_scanners
duration_s: 18
seed: 21
trial: {mode: dynamic}
cell:
  name: nist_testbed_three_scanners
  objects:
    - {type: circle, x: -2.5, y: 0.0, r: 0.15}   # column
    - {type: circle, x: 2.5, y: 0.0, r: 0.15}    # column
    - {type: circle, x: 0.8, y: 1.5, r: 0.05}    # conveyor legs
    - {type: circle, x: 1.6, y: 1.5, r: 0.05}
    - {type: circle, x: 0.8, y: 2.1, r: 0.05}
    - {type: circle, x: 1.6, y: 2.1, r: 0.05}
  scanners:
    - {id: north, x: -1.0, y: 4.4, yaw_deg: -90, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2201, latency_s: 0.2,
       dropout_prob: 0.002, protocol: cola-a}
    - {id: west, x: -2.3, y: 0.0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2202, latency_s: 0.2,
       dropout_prob: 0.002, protocol: cola-b}
    - {id: east, x: 2.3, y: 0.0, yaw_deg: 180, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2203, latency_s: 0.2,
       dropout_prob: 0.002, protocol: scip2}
  protected_area: [[-4.5, -4.5], [4.5, -4.5], [4.5, 4.5], [-4.5, 4.5]]
robot:
  model: ../robots/rail7.yaml
  program: {type: shuttle, from: [-1.0, 0.0], to: [1.0, 0.0], speed_m_s: 1.0}
  reaction_s: 0.113
  decel_m_s2: 5.0
  port: 30002
humans:
  - id: 1
    kind: mannequin
    leg_radius_m: 0.06
    leg_spacing_m: 0.3
    path:
      - {t: 2.0, x: 0.0, y: 4.0}
      - {t: 6.0, x: 0.0, y: 0.7}
      - {t: 8.0, x: 0.0, y: 0.7}
      - {t: 12.0, x: 0.0, y: 4.0}
