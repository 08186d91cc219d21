# bench_e2e_latency: the end-to-end latency benchmark's scenario (bench/e2e/README.md).
# The reference cell with the scanners' latency_s set to 0, so that a scan's
# utime (measurement time) is when the telegram leaves the sim: only software
# latency remains between it and the monitor's command. A mannequin walks from
# 3.3 m toward the robot's path to 1.5 m and back at 1.5 m/s over and over, so
# that the monitor crosses its slow caps and its pause threshold (static mode:
# S ~ 2.45 m at 0.5 m/s) many times. bench/e2e/run_e2e.sh repeats the path's
# cycle (its second point to its last: 4.2 s) until its --seconds are covered;
# as it stands this file is a valid scenario with one cycle.
name: bench_e2e_latency
duration_s: 12
seed: 21
trial: {mode: static}
cell:
  name: nist_testbed_zero_latency
  objects:
    - {type: circle, x: -2.5, y: 0.0, r: 0.15}   # column
    - {type: circle, x: 2.5, y: 0.0, r: 0.15}    # column
    - {type: circle, x: 0.8, y: 1.5, r: 0.05}    # conveyor legs
    - {type: circle, x: 1.6, y: 1.5, r: 0.05}
    - {type: circle, x: 0.8, y: 2.1, r: 0.05}
    - {type: circle, x: 1.6, y: 2.1, r: 0.05}
  scanners:
    - {id: left, x: -2.3, y: 0.0, yaw_deg: 0, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2111, latency_s: 0.0,
       dropout_prob: 0.002}
    - {id: right, x: 2.3, y: 0.0, yaw_deg: 180, fov_deg: 270, resolution_deg: 0.25,
       rate_hz: 25, range_max_m: 20.0, noise_m: 0.01, port: 2112, latency_s: 0.0,
       dropout_prob: 0.002}
  protected_area: [[-4.5, -4.5], [4.5, -4.5], [4.5, 4.5], [-4.5, 4.5]]
robot:
  model: ../robots/rail7.yaml
  program: {type: shuttle, from: [-1.0, 0.0], to: [1.0, 0.0], speed_m_s: 0.5}
  reaction_s: 0.113
  decel_m_s2: 5.0
  port: 30002
humans:
  - id: 1
    kind: mannequin
    leg_radius_m: 0.06
    leg_spacing_m: 0.3
    # Stands at 3.3 m for 3 s (tracks confirmed), then one cycle of 4.2 s:
    # 1.2 s in, 0.3 s at 1.5 m, 1.2 s out, 1.5 s at 3.3 m (the monitor's hold is 1 s).
    path:
      - {t: 0.0, x: 0.0, y: 3.3}
      - {t: 3.0, x: 0.0, y: 3.3}
      - {t: 4.2, x: 0.0, y: 1.5}
      - {t: 4.5, x: 0.0, y: 1.5}
      - {t: 5.7, x: 0.0, y: 3.3}
      - {t: 7.2, x: 0.0, y: 3.3}
