# nist_tim_ust_static_0.5: nist_static_0.5 (same people, robot and timing) in the TiM571 + UST-10LX cell,
# config/cells/nist_testbed_tim_ust.yaml.
# nist_static_0.5: a NIST testbed trial (docs/DESIGN.md#simulator-and-trial-protocol) with the monitor in static SSM
# mode: the TCP shuttles between (-1, 0) and (1, 0) at 0.5 m/s while a mannequin
# is pushed from 4 m toward the robot's path (to 0.7 m) and back, four times
# (4 s each way at 0.825 m/s, 2 s pauses).
name: nist_tim_ust_static_0.5
duration_s: 52
seed: 1
trial: {mode: static}
cell: ../cells/nist_testbed_tim_ust.yaml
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
    path:
      - {t: 2.0, x: 0.0, y: 4.0}
      - {t: 6.0, x: 0.0, y: 0.7}
      - {t: 8.0, x: 0.0, y: 0.7}
      - {t: 12.0, x: 0.0, y: 4.0}
      - {t: 14.0, x: 0.0, y: 4.0}
      - {t: 18.0, x: 0.0, y: 0.7}
      - {t: 20.0, x: 0.0, y: 0.7}
      - {t: 24.0, x: 0.0, y: 4.0}
      - {t: 26.0, x: 0.0, y: 4.0}
      - {t: 30.0, x: 0.0, y: 0.7}
      - {t: 32.0, x: 0.0, y: 0.7}
      - {t: 36.0, x: 0.0, y: 4.0}
      - {t: 38.0, x: 0.0, y: 4.0}
      - {t: 42.0, x: 0.0, y: 0.7}
      - {t: 44.0, x: 0.0, y: 0.7}
      - {t: 48.0, x: 0.0, y: 4.0}
