# Hokuyo URG-04LX(-UG01): Hokuyo product specification URG-04LX. 240 deg
# field of view in 360/1024 deg steps (0.3515625 deg, the datasheet's
# 0.352 deg) at 10 Hz, range 0.02 .. 5.6 m, accuracy +-30 mm below 1 m.
# Its SCIP 2.0 "PP" answer (Hokuyo SCIP 2.0 specification C-42-03320B):
# DMIN 20, DMAX 5600, ARES 1024, AMIN 44, AMAX 725, AFRT 384, SCAN 600 rpm.
# So the 682 beams (steps 44 .. 725, front at 384) run from
# (44 - 384) x 0.3515625 = -119.53125 deg to (725 - 384) x 0.3515625 =
# +119.8828125 deg: an asymmetric range.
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
