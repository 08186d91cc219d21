// The static map learned online (static_map.hpp), with hand-derived log-odds:
// hit +0.9, free -0.4, occupied at >= 1.5, clamp [-2, 3.5], decay 0.1 / s.
#include "ssm/core/tracking/static_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

using namespace ssm::core;

namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr TimeUs kDt = 100'000;   // scans at 10 Hz

// The defaults named above; min_static_s 0 (its own test below).
StaticMapParams params() {
  StaticMapParams p;
  p.min_static_s = 0.0;
  return p;
}

// A scanner at `origin` (fixed frame) seeing a wall x = 3 m for y in [-1, 1]
// (21 beams, echoes at the centres of the cells 3.0..3.1 x 0.1 i..0.1 (i + 1)).
void scan_wall(StaticMap& m, Point2 origin, TimeUs t) {
  for (int i = -10; i <= 10; ++i) m.add_ray(origin, {3.05, 0.1 * i + 0.05}, true, t);
}

TEST(StaticMap, DefaultsAreUsable) { EXPECT_TRUE(static_map_problems(StaticMapParams{}).empty()); }

TEST(StaticMap, EvidenceMustStayPositiveForMinStaticS) {
  StaticMapParams p = params();
  p.min_static_s = 0.5;
  StaticMap m(p);
  // Hit every 0.1 s from kT0: log-odds >= 1.5 from the second hit, positive since kT0.
  for (int k = 0; k <= 5; ++k) {
    m.add_hit({1.05, 0.05}, kT0 + k * kDt);
    EXPECT_EQ(m.occupied({1.05, 0.05}, kT0 + k * kDt), k >= 5) << k;   // 0.5 s after the first hit
  }
  // Cleared to <= 0 (3.5 clamped, -0.01 decay, 12 x -0.4: -1.31) and hit
  // again from 0.7 s: -0.4, then positive from the hit at 0.8 s (0.51), >= 1.5
  // from 1.0 s (2.29), static from 1.3 s: the time started over.
  for (int k = 0; k < 12; ++k) m.add_ray({0.05, 0.05}, {3.05, 0.05}, false, kT0 + 6 * kDt);
  EXPECT_NEAR(m.log_odds({1.05, 0.05}, kT0 + 6 * kDt), -1.31, 1e-5);
  for (int k = 7; k <= 12; ++k) m.add_hit({1.05, 0.05}, kT0 + k * kDt);
  EXPECT_GE(m.log_odds({1.05, 0.05}, kT0 + 12 * kDt), 1.5);
  EXPECT_FALSE(m.occupied({1.05, 0.05}, kT0 + 12 * kDt));
  m.add_hit({1.05, 0.05}, kT0 + 13 * kDt);
  EXPECT_TRUE(m.occupied({1.05, 0.05}, kT0 + 13 * kDt));
}

TEST(StaticMap, AScanCountsEachCellOnceAndAHitBeatsTheBeamsGrazingIt) {
  StaticMap m(params());
  // Ten beams cross the cell 1.0..1.1 x 0..0.1 towards echoes 3 m away, and
  // one echo lands in it: per scan it is a hit (+0.9), not 10 x -0.4.
  std::vector<MapBeam> beams;
  for (int i = 0; i < 10; ++i) beams.push_back({{3.05, 0.005 + 0.01 * i}, true});
  beams.push_back({{1.05, 0.05}, true});
  m.add_scan({0.05, 0.05}, beams, kT0);
  EXPECT_NEAR(m.log_odds({1.05, 0.05}, kT0), 0.9, 1e-6);
  // A cell only crossed: -0.4 once however many beams cross it.
  EXPECT_NEAR(m.log_odds({2.05, 0.05}, kT0), -0.4, 1e-6);
  // The echoes 3 m away: cells 3.0..3.1 x 0..0.1, ten echoes, one hit.
  EXPECT_NEAR(m.log_odds({3.05, 0.05}, kT0), 0.9, 1e-6);
}

TEST(StaticMap, EveryBadParameterIsNamed) {
  StaticMapParams p;
  p.cell_size_m = 0.0;
  p.occupied_log_odds = 4.0;   // above max_log_odds 3.5
  p.min_log_odds = 0.5;
  p.person_travel_m = -1.0;
  const auto probs = static_map_problems(p);
  std::set<std::string> keys;
  for (const auto& pr : probs) keys.insert(pr.key);
  EXPECT_EQ(keys, (std::set<std::string>{"cell_size_m", "occupied_log_odds", "min_log_odds", "person_travel_m"}));
}

TEST(StaticMap, AWallSeenTwiceIsOccupied) {
  StaticMap m(params());
  scan_wall(m, {0, 0}, kT0);
  // One hit: 0.9 < 1.5.
  EXPECT_NEAR(m.log_odds({3.05, 0.05}, kT0), 0.9, 1e-6);
  EXPECT_FALSE(m.occupied({3.05, 0.05}, kT0));
  scan_wall(m, {0, 0}, kT0 + kDt);
  // Two hits 0.1 s apart: 0.9 - 0.01 (decay) + 0.9 = 1.79 >= 1.5.
  EXPECT_NEAR(m.log_odds({3.05, 0.05}, kT0 + kDt), 1.79, 1e-5);
  for (int i = -10; i <= 10; ++i) EXPECT_TRUE(m.occupied({3.05, 0.1 * i + 0.05}, kT0 + kDt)) << i;
  // The free space in front: every cell crossed on the way, -0.4 per beam
  // through it, clamped at -2; the cell next to the scanner is crossed by all 21.
  EXPECT_NEAR(m.log_odds({0.05, 0.05}, kT0 + kDt), -2.0, 1e-6);
  EXPECT_LT(m.log_odds({2.55, 0.05}, kT0 + kDt), 0.0);
  // Within free_margin_m (0.2 m) of the echo nothing is cleared: 2.85 m (the
  // beam stops at 2.85, in the cell 2.8..2.9) is cleared, 2.95 is not.
  EXPECT_EQ(m.log_odds({2.95, 0.05}, kT0 + kDt), 0.0);
  EXPECT_FALSE(m.occupied({2.95, 0.05}, kT0 + kDt));
  // occupied_near looks 0.1 m around: the point 2.96 m sees the wall's cell.
  EXPECT_TRUE(m.occupied_near({2.96, 0.05}, kT0 + kDt));
  EXPECT_FALSE(m.occupied_near({2.75, 0.05}, kT0 + kDt));
  // A wider look-up (a track's radius): 0.3 m around 2.75 (2.45..3.05)
  // reaches the wall's cell 3.0..3.1. Never wider than 4 cells: 1 m around
  // 2.55 looks at 2.15..2.95 only.
  EXPECT_TRUE(m.occupied_near({2.75, 0.05}, kT0 + kDt, 0.3));
  EXPECT_FALSE(m.occupied_near({2.55, 0.05}, kT0 + kDt, 1.0));
}

TEST(StaticMap, AWalkerCrossingIsNeverOccupied) {
  StaticMap m(params());
  // A leg crossing y at 1.5 m/s, seen at 10 Hz: 0.15 m per scan, so each cell
  // gets at most one hit (0.9 < 1.5), and the beams behind it clear it later.
  for (int k = 0; k < 30; ++k) {
    const TimeUs t = kT0 + k * kDt;
    const Point2 leg{2.05, -2.0 + 0.15 * k};
    m.add_ray({0, 0}, leg, true, t);
    for (int j = 0; j < 30; ++j) {
      const Point2 p{2.05, -2.0 + 0.15 * j};
      EXPECT_FALSE(m.occupied(p, t)) << "scan " << k << " place " << j;
    }
    // The rest of the scan: beams past the walker out to 6 m.
    for (int j = 0; j < 30; ++j)
      if (j != k) m.add_ray({0, 0}, {6.0 * 2.05 / std::hypot(2.05, -2.0 + 0.15 * j), 6.0 * (-2.0 + 0.15 * j) / std::hypot(2.05, -2.0 + 0.15 * j)}, false, t);
  }
}

TEST(StaticMap, EvidenceDecays) {
  StaticMap m(params());
  scan_wall(m, {0, 0}, kT0);
  scan_wall(m, {0, 0}, kT0 + kDt);   // 1.79 at kT0 + 0.1 s
  // 1.79 - 0.1 * dt >= 1.5 while dt <= 2.9 s.
  EXPECT_TRUE(m.occupied({3.05, 0.05}, kT0 + kDt + 2'800'000));
  EXPECT_FALSE(m.occupied({3.05, 0.05}, kT0 + kDt + 3'000'000));
  EXPECT_NEAR(m.log_odds({3.05, 0.05}, kT0 + kDt + 10'000'000), 0.79, 1e-5);
  EXPECT_EQ(m.log_odds({3.05, 0.05}, kT0 + kDt + 20'000'000), 0.0);   // decays to 0, never past it
}

TEST(StaticMap, RayTracedFreeSpaceClearsAWallThatWent) {
  StaticMap m(params());
  for (int k = 0; k < 3; ++k) scan_wall(m, {0, 0}, kT0 + k * kDt);   // 0.9 + 0.89 + 0.89 = 2.68
  EXPECT_NEAR(m.log_odds({3.05, 0.05}, kT0 + 2 * kDt), 2.68, 1e-5);
  // The wall is gone; a beam to (6.05, 0.05) crosses the cell 3.0..3.1 x
  // 0..0.1 once (y 0.025 there): -0.4 (and -0.01 decay) each scan.
  const auto clear = [&](int k) { m.add_ray({0, 0}, {6.05, 0.05}, false, kT0 + k * kDt); };
  clear(3);   // 2.27
  clear(4);   // 1.86
  EXPECT_TRUE(m.occupied({3.05, 0.05}, kT0 + 4 * kDt));
  clear(5);   // 1.45 < 1.5
  EXPECT_NEAR(m.log_odds({3.05, 0.05}, kT0 + 5 * kDt), 1.45, 1e-5);
  EXPECT_FALSE(m.occupied({3.05, 0.05}, kT0 + 5 * kDt));
}

TEST(StaticMap, FixedFramePointsFromAMovingScannerAccumulate) {
  StaticMap m(params());
  // A post at (4.05, 1.05) in the fixed frame, seen from a scanner that moves
  // 0.5 m and turns 30 deg between the scans: the scanner measures it at
  // different places in its own frame, but mapped through its pose both hits
  // land in one cell (0.9 + 0.89 = 1.79).
  const Point2 post{4.05, 1.05};
  const Pose2 a{0.0, 0.0, 0.0}, b{0.5, -0.2, 0.5236};
  const Point2 in_a = inverse_transform(a, post), in_b = inverse_transform(b, post);
  ASSERT_GT(distance(in_a, in_b), 0.4);   // not the same place in the scanner's frame
  m.add_ray({a.x_m, a.y_m}, transform(a, in_a), true, kT0);
  m.add_ray({b.x_m, b.y_m}, transform(b, in_b), true, kT0 + kDt);
  EXPECT_NEAR(m.log_odds(post, kT0 + kDt), 1.79, 1e-5);
  EXPECT_TRUE(m.occupied(post, kT0 + kDt));
  // The same scans' points taken as fixed-frame points unmapped: two cells, one hit each.
  StaticMap raw(params());
  raw.add_hit(in_a, kT0);
  raw.add_hit(in_b, kT0 + kDt);
  EXPECT_FALSE(raw.occupied(in_a, kT0 + kDt));
  EXPECT_FALSE(raw.occupied(in_b, kT0 + kDt));
}

TEST(StaticMap, TheWindowForgetsCellsAnExtentAway) {
  StaticMapParams p = params();
  p.extent_m = 5.12;   // 52 cells of 0.1 m (ceil 51.2)
  StaticMap m(p);
  ASSERT_EQ(m.window_cells(), 52);
  m.add_hit({0.05, 0.05}, kT0);
  m.add_hit({0.05, 0.05}, kT0);
  EXPECT_TRUE(m.occupied({0.05, 0.05}, kT0));
  // 52 cells further on x the same slot holds another cell: the first is unknown now.
  m.add_hit({5.25, 0.05}, kT0);
  EXPECT_EQ(m.log_odds({0.05, 0.05}, kT0), 0.0);
  EXPECT_NEAR(m.log_odds({5.25, 0.05}, kT0), 0.9, 1e-6);
}

TEST(StaticMap, NonFiniteInputIsIgnored) {
  StaticMap m(params());
  m.add_ray({0, 0}, {NAN, 1.0}, true, kT0);
  m.add_hit({INFINITY, 0.0}, kT0);
  EXPECT_EQ(m.log_odds({0.05, 0.05}, kT0), 0.0);
  EXPECT_FALSE(m.occupied_near({NAN, 0.0}, kT0));
}

}  // namespace
