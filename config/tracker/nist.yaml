# Tracker configuration for the NIST SSM testbed (tracker/README.md documents every key).
# The background is given on the command line (--background FILE), recorded on
# the empty cell with `tracker --config config/tracker/nist.yaml --record-background FILE --frames 50`.
cell: ../cells/nist_testbed.yaml
impl: legs
channels: {tracks: TRACKS, occlusion: OCCLUSION, scan_prefix: SCAN_, health: HEALTH}
assembler:
  max_wait_s: 0.03        # a frame waits at most this for the other scanners (scans at 25 Hz: 40 ms)
  silent_timeout_s: 0.2   # a scanner with nothing usable for this long is silent: DEGRADED
scan_check: {absurd_factor: 1.5}   # ranges beyond 1.5 x range_max reject the whole scan
fault_period_s: 0.04      # FAULT lists at the scan rate while every scanner is silent
health_rate_hz: 2
record_timeout_s: 30
pipeline:
  background_tolerance_m: 0.10
  occlusion_every_n_frames: 1
  cluster: {jump_m: 0.08, max_gap_beams: 1, cluster_tolerance_m: 0.06, max_points: 1000}
  legs: {min_points: 3, min_width_m: 0.0, max_width_m: 0.40, merge_distance_m: 0.12,
         max_leg_separation_m: 0.6, leg_radius_m: 0.06, min_radius_m: 0.2}
  tracks: {accel_var_m2_s4: 4.0, meas_var_m2: 0.0025, init_vel_var_m2_s2: 1.0,
           gate_mahalanobis2: 13.8, gate_distance_m: 1.0, confirm_hits: 3, confirm_window: 5,
           coast_timeout_s: 1.0, tentative_timeout_s: 0.2, radius_smoothing: 0.3}
  occlusion: {same_range_m: 0.05, max_merge_span_rad: 0.0873, min_area_m2: 0.0001}
# Authentication (tracker/README.md, docs/authentication.md): every scan must be
# signed with one of key_files by the scanner's one sender (scanner_driver
# --sender, default scanner_<id>); TRACKS and OCCLUSION are signed as `tracker`.
scans:
  key_files: [../keys/demo_cell.key]
  senders: {left: scanner_left, right: scanner_right}
auth:
  max_age_s: 2.0          # a scan utime older than this (tracker clock) is rejected: out_of_window
  max_future_s: 0.2       # ... or newer than now + this
  max_clock_skew_s: 0.05  # a scanner host's clock ahead by more: TRACKS FAULT "clock skew"
  hold_s: 1.0             # TRACKS stay FAULT this long after a channel's last rejected scan
signing: {sender: tracker, key_file: ../keys/demo_cell.key}
