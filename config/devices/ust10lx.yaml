# Hokuyo UST-10LX: Hokuyo product specification UST-10LX. 270 deg field of
# view, 0.25 deg (1081 beams; SCIP steps 0 .. 1080, front step 540, 1440
# steps a turn) at 40 Hz, SCIP 2.0 over Ethernet on TCP 10940 (factory
# address 192.168.0.10). Guaranteed range 0.06 .. 10 m, largest reported
# range 30 m: range_max_m is 30 so that real echoes beyond 10 m are not
# refused as absurd (more than 1.5 x range_max_m). Accuracy +-40 mm.
device:
  protocol: scip2
  port: 10940
  start_deg: -135
  end_deg: 135
  resolution_deg: 0.25
  rate_hz: 40
  range_min_m: 0.06
  range_max_m: 30
  noise_m: 0.04
