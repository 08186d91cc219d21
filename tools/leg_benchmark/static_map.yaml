# The static map's tuning for the leg_tracker benchmark bags
# (run_leg_benchmark.sh merges it over config/tracker/nist.yaml's static_map).
# Coarser than the cell's: these scans are 7.5-10 Hz from a moving base whose
# odometry drifts, so an echo is static after one hit (remembered: 2.0 decays
# to 0.8 in 12 s), and a point within
# 0.3 m of an occupied cell is static; a leg out of every track's reach
# starts a track only in free space seen before (unknown space: the edge of
# what the laser has seen, where walls come into view). Not for a cell with
# people in it from the start: see tracker/README.md, "A static map learned online".
# `legs:` is merged over pipeline.legs, for every background mode: without a
# recorded background every wall end and table side is foreground, and a
# cluster whose echoes lie within 0.07 x its width of a straight line is such
# an edge, not a leg (tracker/README.md, "Per frame").
legs:
  min_thickness_ratio: 0.07
static_map:
  hit_log_odds: 2.0
  occupied_log_odds: 0.8
  query_radius_m: 0.3
  track_clearance_m: 0.3
  birth_max_log_odds: -0.5
  min_static_s: 0.0
