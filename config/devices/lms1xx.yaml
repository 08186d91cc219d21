# SICK LMS1xx (LMS111-10100, outdoor): SICK product datasheet LMS111-10100.
# 270 deg field of view; 0.25 deg at 25 Hz or 0.5 deg at 50 Hz: this profile
# is the 0.25 deg / 25 Hz mode (1081 beams). Operating range 0.5 .. 20 m;
# statistical error 12 mm typical (SICK support knowledge base, "Measurement
# Errors LMSxxx"). Speaks CoLa-A on 2111 and CoLa-B on 2112
# (SOPAS ET sets the Ethernet address); this profile uses CoLa-A.
device:
  protocol: cola-a
  port: 2111
  start_deg: -135
  end_deg: 135
  resolution_deg: 0.25
  rate_hz: 25
  range_min_m: 0.5
  range_max_m: 20
  noise_m: 0.012
