# SICK LMS5xx (LMS511-10100 PRO): SICK product datasheet LMS511-10100 PRO.
# 190 deg field of view (-5 .. 185 deg in SICK's frame, -95 .. 95 deg in the
# scanner frame here); resolution 0.1667 .. 1 deg at 25 .. 100 Hz: this
# profile is the 0.25 deg / 25 Hz mode (761 beams). Range up to 80 m; the
# near limit is taken as 0.7 m. Statistical error 7 mm at 1 .. 10 m
# (high-resolution mode; SICK support knowledge base, "Measurement Errors
# LMSxxx"). CoLa-A on 2111 (CoLa-B on 2112).
device:
  protocol: cola-a
  port: 2111
  start_deg: -95
  end_deg: 95
  resolution_deg: 0.25
  rate_hz: 25
  range_min_m: 0.7
  range_max_m: 80
  noise_m: 0.007
