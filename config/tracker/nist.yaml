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
         max_leg_separation_m: 0.8, leg_radius_m: 0.06, min_radius_m: 0.2,
         min_thickness_ratio: 0.0, straight_min_width_m: 0.1}   # no shape test: the background leaves only what changed
  tracks:
    accel_var_m2_s4: 9.0          # walking, stopping, turning: (3 m/s^2)^2 white acceleration
    meas_var_m2: 0.0025           # centre from both legs: (5 cm)^2
    init_vel_var_m2_s2: 1.0
    one_leg_meas_var_m2: 0.01     # one leg + the hidden one's remembered position: (10 cm)^2
    lone_leg_meas_var_m2: 0.04    # one leg, the other unknown: the leg itself, (20 cm)^2
    leg_memory_s: 0.5             # a hidden leg is remembered this long
    both_legs_width_m: 0.16       # a cluster this wide is both legs together
    leg_spread_m: 0.2             # legs' typical distance from the centre (association cost scale)
    leg_gate_m: 0.55              # a leg within this + gate_sigmas sigma of a predicted centre may be its
    gate_sigmas: 3.0
    gate_distance_m: 1.0          # never farther
    step_reach_m: 1.2             # a track with one leg takes a free leg this close to it as its second
    birth_exclusion_m: 0.4        # no track born from a leg pair this close to a track
    lone_birth_exclusion_m: 1.2   # nor from a lone leg this close (a walker's legs are up to a step apart)
    confirm_hits: 3               # measurements ...
    confirm_s: 0.08               # ... spanning at least this long confirm (3 scans at 25 Hz)
    coast_after_s: 0.2            # unmeasured this long (even hidden): coasting
    coast_timeout_s: 1.0          # missed this long where a scan could see it: deleted
    hidden_timeout_s: 2.0         # unmeasured this long, hidden or not: deleted
    tentative_timeout_s: 0.2
    radius_smoothing: 0.3
    gait:                         # a walker's feet (tracker/README.md, "Person tracks")
      still_m: 0.03               # a leg this close to where it landed stands
      min_speed_m_s: 0.4          # slower: no gait (standing, shuffling)
      min_swing_s: 0.15           # a foot that lifted off lands no sooner
      gait_still_s: 0.12          # a leg standing this long while the body moves: walking ...
      gait_memory_s: 0.5          # ... for this long after
      meas_var_m2: 0.02           # variance of a walker's centre from its feet: (14 cm)^2
      swing_speed_factor: 2.0     # a hidden foot that lifted off swings at this x the body's speed
      landing_ahead_m: 0.1        # a swinging foot this far ahead of the body is landing
  visibility: {body_radius_m: 0.25, occluder_margin_m: 0.35}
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
# The static map learned while tracking (`--background online` or
# `background: online`; tracker/README.md, "A static map learned online").
# Unused with a recorded background or `none`; every key required when used.
static_map:
  cell_size_m: 0.10          # grid cell side
  extent_m: 51.2             # side of the square window kept (ring buffer: a moving base needs no copy)
  hit_log_odds: 0.9          # per echo not within track_clearance_m of a person track
  free_log_odds: 0.4         # per beam crossing a cell on its way to its echo
  occupied_log_odds: 1.5     # static from here: an echo seen twice
  min_log_odds: -2.0
  max_log_odds: 3.5
  decay_per_s: 0.1           # |log-odds| lost per second (a moved chair, drift, out of view)
  free_margin_m: 0.2         # a beam clears up to this short of its echo
  max_free_range_m: 10.0     # and at most this far (this far when it had no echo)
  track_clearance_m: 0.6     # echoes this close to a person track never count as hits
  person_travel_m: 0.5       # a track that moved this far over the ground is a person for good
  query_radius_m: 0.10       # a foreground point this close to an occupied cell is static
  birth_max_log_odds: 0.0    # a leg out of every track's reach starts one only at or below this (0: unknown space may)
  min_static_s: 0.5          # and a cell is static only once its evidence stayed positive this long (a planted foot is not)
