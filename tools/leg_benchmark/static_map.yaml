# The tuning for the leg_tracker benchmark bags (run_leg_benchmark.sh merges
# each section over config/tracker/nist.yaml's), chosen on those bags
# (docs/real_data.md, runs 4-7).
# static_map: coarser than the cell's. These scans are 7.5-10 Hz from a
# moving base whose odometry drifts, so an echo is static after one hit
# (remembered: 2.0 decays to 0.8 in 12 s), and a point within 0.3 m of an
# occupied cell is static. A leg out of every track's reach starts a track
# anywhere not occupied (0.7 < 0.8; the cell's 0 would need space a beam has
# crossed). Not for a cell with people in it from the start: see
# tracker/README.md, "A static map learned online".
# legs: for every background mode. Without a recorded background every wall
# end and table side is foreground, and a cluster whose echoes lie within
# 0.07 x its width of a straight line is such an edge, not a leg
# (tracker/README.md, "Per frame").
# tracks: the cell's times are for 25 Hz scans. At 7.5 Hz, 3 measurements
# take 0.27 s and a tentative track missed once is gone within 0.2 s; people
# cross the benchmark's sector in 1-2 s. Two measurements confirm, and a
# tentative track outlives one missed scan (0.4 s).
legs:
  min_thickness_ratio: 0.07
static_map:
  hit_log_odds: 2.0
  occupied_log_odds: 0.8
  query_radius_m: 0.3
  track_clearance_m: 0.3
  birth_max_log_odds: 0.7
  min_static_s: 0.0
tracks:
  confirm_hits: 2
  tentative_timeout_s: 0.4
