# SICK TiM7xx (TiM781-2174101): SICK product datasheet TiM781-2174101.
# 270 deg field of view, 0.33 deg at 15 Hz, range 0.05 .. 25 m; statistical
# error 20 mm (1 sigma). The datasheet's 0.33 deg is 1/3 deg rounded (811
# beams over 270 deg): resolution_deg is 1/3 to 16 digits so that it divides
# the range into whole steps, as the cell schema requires. Speaks CoLa-A on
# 2111 and CoLa-B on 2112; this profile uses CoLa-B.
device:
  protocol: cola-b
  port: 2112
  start_deg: -135
  end_deg: 135
  resolution_deg: 0.3333333333333333
  rate_hz: 15
  range_min_m: 0.05
  range_max_m: 25
  noise_m: 0.02
