# Hokuyo URG-04LX(-UG01): Hokuyo product specification URG-04LX. 240 deg
# field of view in 360/1024 deg steps (0.3515625 deg, the datasheet's
# 0.352 deg) at 10 Hz, range 0.02 .. 5.6 m, accuracy +-30 mm below 1 m.
# Measured steps 44 .. 725 of 1024 with the front at step 384 (the SCIP
# "PP" answer), so the 682 beams run from (44 - 384) x 0.3515625 =
# -119.53125 deg to (725 - 384) x 0.3515625 = +119.8828125 deg: asymmetric.
# The device is a USB serial port (SCIP 2.0): the driver needs a
# serial-to-TCP bridge (e.g. ser2net, scanner_driver/README.md) on the
# port below, chosen to match the Ethernet Hokuyo models.
device:
  protocol: scip2
  port: 10940
  start_deg: -119.53125
  end_deg: 119.8828125
  resolution_deg: 0.3515625
  rate_hz: 10
  range_min_m: 0.02
  range_max_m: 5.6
  noise_m: 0.03
