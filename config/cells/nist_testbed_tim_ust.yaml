# The reference cell (nist_testbed.yaml: the NIST SSM testbed geometry, robot
# frame, metres) with its two scanners replaced by real device models where they
# stand: a SICK TiM571 at the left column base (CoLa-B on 2112, 270 deg at
# 1/3 deg, 15 Hz, 0.05-25 m) and a Hokuyo UST-10LX at the right one (SCIP 2.0 on
# 10940, 270 deg at 0.25 deg, 40 Hz, 0.06-10 m), facing each other.
# Each scanner takes its model's protocol, port, angular range, resolution, rate,
# range limits and noise from its device profile (config/devices/tim5xx.yaml,
# ust10lx.yaml: 1/3 deg to 16 digits so that it divides 270 deg into whole steps;
# the UST's range_max_m 30, its largest reported range). Added here: latency_s,
# the time from measuring to the scan on the wire, about one scan period plus
# the device's output (TiM571 response time 67 ms at 15 Hz; the UST-10LX's
# 25 ms scan), rounded up; and the reference cell's dropout.
cell:
  name: nist_testbed_tim_ust
  objects:
    - {type: circle, x: -2.5, y: 0.0, r: 0.15}   # column
    - {type: circle, x: 2.5, y: 0.0, r: 0.15}    # column
    - {type: circle, x: 0.8, y: 1.5, r: 0.05}    # conveyor legs
    - {type: circle, x: 1.6, y: 1.5, r: 0.05}
    - {type: circle, x: 0.8, y: 2.1, r: 0.05}
    - {type: circle, x: 1.6, y: 2.1, r: 0.05}
  scanners:
    - {id: tim, x: -2.3, y: 0.0, yaw_deg: 0, device: tim5xx, latency_s: 0.1, dropout_prob: 0.002}
    - {id: ust, x: 2.3, y: 0.0, yaw_deg: 180, device: ust10lx, latency_s: 0.05, dropout_prob: 0.002}
  # Where people are tracked and occlusions matter.
  protected_area: [[-4.5, -4.5], [4.5, -4.5], [4.5, 4.5], [-4.5, 4.5]]
robot:
  model: ../robots/rail7.yaml
