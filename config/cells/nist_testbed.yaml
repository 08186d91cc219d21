# Reference cell: the NIST SSM testbed geometry (docs/DESIGN.md#simulator-and-trial-protocol), robot frame, metres.
# The rail runs along x through y = 0 between two columns; a scanner stands at
# each column base, facing the other; a conveyor's four legs stand at y 1.5..2.1.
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
  # Where people are tracked and occlusions matter.
  protected_area: [[-4.5, -4.5], [4.5, -4.5], [4.5, 4.5], [-4.5, 4.5]]
robot:
  model: ../robots/rail7.yaml
