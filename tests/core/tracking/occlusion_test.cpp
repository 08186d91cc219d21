// Occlusion polygons (docs/DESIGN.md#occlusion-polygons) on hand-computed layouts. Two scanners face each
// other 4 m apart with three 45-degree beams each (so every echo has simple
// coordinates), range_max = 5*sqrt(2): a beam without echo ends at (+-5, +-5)
// relative to the scanner.
//   A at (0,0) facing +x: beams at -45, 0, +45 deg.   B at (4,0) facing -x.
// One object: A's middle beam hits (1.5,0), B's hits (2.5,0). The only region
// neither sees is the diamond between the two hits, closed where A's edge
// (1.5,0)-(5,5) crosses B's edge (-1,5)-(2.5,0): k = 1/7 -> (2, 5/7).
#include "ssm/core/tracking/occlusion.hpp"

#include <gtest/gtest.h>

#include "cell/tracker_test_cell.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace ssm::core;

namespace {

ScannerConfig coarse_scanner(const char* id, Pose2 pose) {
  ScannerConfig s;
  s.id = id;
  s.pose = pose;
  s.fov_rad = std::numbers::pi / 2;
  s.resolution_rad = std::numbers::pi / 4;
  s.rate_hz = 25;
  s.range_min_m = 0.05;
  s.range_max_m = 5.0 * std::sqrt(2.0);
  return s;
}

// Rotates a ccw polygon to start at its lexicographically smallest vertex.
Polygon canonical(Polygon p) {
  auto it = std::min_element(p.begin(), p.end(), [](Point2 a, Point2 b) {
    return a.x_m < b.x_m - 1e-6 || (std::abs(a.x_m - b.x_m) <= 1e-6 && a.y_m < b.y_m);
  });
  std::rotate(p.begin(), it, p.end());
  return p;
}

void expect_polygon(const Polygon& got, const Polygon& want) {
  ASSERT_EQ(got.size(), want.size());
  const Polygon g = canonical(got);
  for (std::size_t i = 0; i < want.size(); ++i) {
    // Ranges are floats (as in laser_scan_t): micrometre agreement.
    EXPECT_NEAR(g[i].x_m, want[i].x_m, 1e-6) << "vertex " << i;
    EXPECT_NEAR(g[i].y_m, want[i].y_m, 1e-6) << "vertex " << i;
  }
}

// Finds the polygon whose canonical first vertex is `first`.
const Polygon* find_starting_at(const std::vector<Polygon>& polys, Point2 first) {
  for (const auto& p : polys) {
    const Polygon c = canonical(p);
    if (std::abs(c[0].x_m - first.x_m) < 1e-6 && std::abs(c[0].y_m - first.y_m) < 1e-6) return &p;
  }
  return nullptr;
}

struct TwoScanners : ::testing::Test {
  ScanProjector a{coarse_scanner("a", {0, 0, 0})};
  ScanProjector b{coarse_scanner("b", {4, 0, std::numbers::pi})};
  std::vector<float> ra, rb;
  std::vector<ScannerView> views() { return {{&a, &ra}, {&b, &rb}}; }
  OcclusionParams params;
};

}  // namespace

TEST_F(TwoScanners, ScannerGraphIsPointsInScanOrderThenTheScanner) {
  ra = {0.0f, 1.5f, 0.0f};
  const Graph g = scanner_graph({&a, &ra}, {}, params);
  ASSERT_EQ(g.nodes.size(), 4u);
  EXPECT_NEAR(g.nodes[0].x_m, 5.0, 1e-9);
  EXPECT_NEAR(g.nodes[0].y_m, -5.0, 1e-9);
  EXPECT_NEAR(g.nodes[1].x_m, 1.5, 1e-6);
  EXPECT_NEAR(g.nodes[2].y_m, 5.0, 1e-9);
  EXPECT_EQ(g.nodes[3], (Point2{0, 0}));
  const std::vector<std::pair<int, int>> edges{{3, 0}, {0, 1}, {1, 2}, {2, 3}};
  EXPECT_EQ(g.edges, edges);
}

TEST_F(TwoScanners, OneObjectBetweenThemLeavesTheDiamondBetweenTheHits) {
  ra = {0.0f, 1.5f, 0.0f};
  rb = {0.0f, 1.5f, 0.0f};
  const auto polys = occluded_regions(views(), {}, params);
  ASSERT_EQ(polys.size(), 1u);
  expect_polygon(polys[0], {{1.5, 0}, {2, -5.0 / 7}, {2.5, 0}, {2, 5.0 / 7}});
  // Occluded flags by interior point.
  EXPECT_TRUE(is_occluded({2.0, 0.0}, views()));
  EXPECT_TRUE(is_occluded({2.0, 0.6}, views()));
  EXPECT_FALSE(is_occluded({1.0, 0.0}, views()));   // A sees it
  EXPECT_FALSE(is_occluded({3.0, 0.0}, views()));   // B sees it
  EXPECT_FALSE(is_occluded({2.0, 1.5}, views()));   // both beams at 45 deg pass above the object
}

TEST_F(TwoScanners, ProtectedAreaSplitsEdgesButKeepsTheSameRegion) {
  ra = {0.0f, 1.5f, 0.0f};
  rb = {0.0f, 1.5f, 0.0f};
  // The area's boundary crosses the scanners' edges (new nodes), but all of it
  // except the diamond is seen by one scanner or the other.
  const Polygon area{{1.2, -0.9}, {2.8, -0.9}, {2.8, 0.9}, {1.2, 0.9}};
  const auto polys = occluded_regions(views(), area, params);
  ASSERT_EQ(polys.size(), 1u);
  expect_polygon(polys[0], {{1.5, 0}, {2, -5.0 / 7}, {2.5, 0}, {2, 5.0 / 7}});
}

TEST_F(TwoScanners, TwoObjectsBetweenThem) {
  // Second object where the 45-degree beams cross: A hits (1.8,1.8), B hits (2.2,1.8).
  const float r45 = static_cast<float>(1.8 * std::sqrt(2.0));
  ra = {0.0f, 1.5f, r45};
  rb = {r45, 1.5f, 0.0f};
  const Polygon area{{1.2, -0.9}, {2.8, -0.9}, {2.8, 1.5}, {1.2, 1.5}};
  const auto polys = occluded_regions(views(), area, params);
  ASSERT_EQ(polys.size(), 3u);
  // Between the objects: A's edge (1.5,0)-(1.8,1.8) is x = 1.5 + y/6, B's edge
  // (2.5,0)-(2.2,1.8) is x = 2.5 - y/6; at the area's top (y = 1.5) 1.75 and 2.25.
  const Polygon* mid = find_starting_at(polys, {1.5, 0});
  ASSERT_NE(mid, nullptr);
  expect_polygon(*mid, {{1.5, 0}, {2, -5.0 / 7}, {2.5, 0}, {2.25, 1.5}, {1.75, 1.5}});
  // Above A's 45-degree beam and left of B's view: A's ray y = x meets x = 1.2 and y = 1.5.
  const Polygon* left = find_starting_at(polys, {1.2, 1.2});
  ASSERT_NE(left, nullptr);
  expect_polygon(*left, {{1.2, 1.2}, {1.5, 1.5}, {1.2, 1.5}});
  // Beyond B's ray x = 4 - y (outside B's FOV and behind A's second object).
  const Polygon* right = find_starting_at(polys, {2.5, 1.5});
  ASSERT_NE(right, nullptr);
  expect_polygon(*right, {{2.5, 1.5}, {2.8, 1.2}, {2.8, 1.5}});
  EXPECT_TRUE(is_occluded({2.0, 1.2}, views()));
  EXPECT_TRUE(is_occluded({1.3, 1.45}, views()));
  EXPECT_TRUE(is_occluded({2.7, 1.4}, views()));
  EXPECT_FALSE(is_occluded({1.5, 1.0}, views()));
  EXPECT_FALSE(is_occluded({2.5, 1.0}, views()));
}

TEST(OcclusionGraph, MergeSplitsCrossingEdgesAtANewNodeJoinedToAllFourEnds) {
  Graph g1{{{0, 0}, {2, 2}}, {{0, 1}}};
  Graph g2{{{0, 2}, {2, 0}}, {{0, 1}}};
  const Graph m = merge_graphs({g1, g2});
  ASSERT_EQ(m.nodes.size(), 5u);
  EXPECT_EQ(m.nodes[4], (Point2{1, 1}));
  ASSERT_EQ(m.edges.size(), 4u);
  for (int end = 0; end < 4; ++end)
    EXPECT_EQ(std::count_if(m.edges.begin(), m.edges.end(),
                            [&](auto e) { return (e.first == 4 && e.second == end) ||
                                                 (e.second == 4 && e.first == end); }),
              1);
}

TEST(OcclusionGraph, FacesOfASquareWithADiagonalAreNormalisedAndOuterDropped) {
  // 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1), diagonal 1-3.
  Graph g{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {1, 3}}};
  auto faces = find_faces(g);
  ASSERT_EQ(faces.size(), 2u);
  std::sort(faces.begin(), faces.end(), [](auto& a, auto& b) { return a.nodes < b.nodes; });
  EXPECT_EQ(faces[0].nodes, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(faces[1].nodes, (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(faces[0].interior.x_m, 1.0 / 3, 1e-12);
  EXPECT_NEAR(faces[0].interior.y_m, 1.0 / 3, 1e-12);
}

TEST(OcclusionGraph, ShrinkMergesEqualRangesAndFarPointsOutsideTheArea) {
  ScannerConfig s;
  s.id = "s";
  s.fov_rad = deg_to_rad(180);
  s.resolution_rad = deg_to_rad(1);
  s.range_max_m = 20;
  const ScanProjector proj(s);
  // Everything at 3 m: runs of at most 5 degrees -> 181 beams become 37 points.
  std::vector<float> r(181, 3.0f);
  const Graph g = scanner_graph({&proj, &r}, {}, OcclusionParams{});
  EXPECT_EQ(g.nodes.size(), 37u + 1u);
  // No echo at all (20 m) with a small area near the scanner: far points merge
  // while their chord stays outside the area: far fewer nodes.
  std::vector<float> none(181, 0.0f);
  const Polygon area{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const Graph far = scanner_graph({&proj, &none}, area, OcclusionParams{});
  EXPECT_LT(far.nodes.size(), 8u);
  EXPECT_GE(far.nodes.size(), 3u);
  // The result still covers the part of the area in the FOV (x > 0).
  Polygon poly;
  for (const auto& e : far.edges) poly.push_back(far.nodes[e.first]);
  for (Point2 c : {Point2{0.99, -0.99}, Point2{0.99, 0.99}, Point2{0.5, 0}})
    EXPECT_TRUE(contains(poly, c)) << c.x_m << "," << c.y_m;
}

// The NIST cell (scanners at (-+2.3, 0) facing each other, conveyor legs at
// x 0.8/1.6, y 1.5/2.1) with a person at (0, 4): legs of radius 0.06 at
// (-0.1, 4) and (0.1, 4). Hand-derived: the left scanner's ray past the left
// leg, (-2.3,0) + t (2.2, 4), and the right scanner's ray past the right leg,
// (2.3,0) + t (-2.2, 4), cross at (0, 4.18): hidden from both. The floor in
// front of the person, e.g. (0, 3.6), (0.3, 3.0), (-0.3, 3.3), is seen by the
// left scanner (the person is farther along those bearings, nothing nearer).
// Regression: the face in front of the person is bounded by shrunk chords
// across the legs; its mean at a two-echo corner on a leg lay behind the
// echoes and the whole 1.1 m2 face was called hidden.
TEST(OcclusionNist, PersonInFrontOfTheConveyorHidesOnlyWhatIsBehindThem) {
  const auto cell = ssm::test::nist_cell();
  SynthScene people;
  add_person(people, {0.0, 4.0}, -std::numbers::pi / 2);
  const auto frame = ssm::test::synth_frame(cell, people, 0);
  const auto empty = ssm::test::synth_frame(cell, {}, 0);
  std::vector<ScanProjector> proj;
  for (const auto& s : cell.scanners) proj.emplace_back(s);
  std::vector<ScannerView> now, bg;
  for (std::size_t i = 0; i < proj.size(); ++i) {
    now.push_back({&proj[i], &frame.scans[i]->ranges_m});
    bg.push_back({&proj[i], &empty.scans[i]->ranges_m});
  }
  const auto regions = occluded_regions(now, cell.protected_area, OcclusionParams{}, &bg);
  auto covered = [&](Point2 p) {
    return std::any_of(regions.begin(), regions.end(), [&](const Polygon& r) { return contains(r, p); });
  };
  EXPECT_TRUE(covered({0.0, 4.18}));
  for (Point2 seen : {Point2{0.0, 3.6}, Point2{0.3, 3.0}, Point2{-0.3, 3.3}, Point2{0.5, 2.5}})
    EXPECT_FALSE(covered(seen)) << seen.x_m << "," << seen.y_m;
  // Everything dynamic is the person's own shadow: within 0.6 m of them.
  for (const auto& r : regions)
    for (const auto& v : r) EXPECT_LT(distance(v, {0.0, 4.0}), 0.8) << v.x_m << "," << v.y_m;
}

TEST(OcclusionGraph, InteriorPointIsAtTheLargestConvexCorner) {
  // A 2 x 1 rectangle with a 1 cm notch in its bottom edge, numbered from the
  // notch: node 0's corner is convex but tiny, its mean only 3 mm above the
  // edge. The largest corners are (2,1) and (0,1) (twice the area: 2); the first
  // of them, (2,1), gives the mean ((2+2+0)/3, (0+1+1)/3).
  const Graph g{{{0.9, 0}, {1.0, 0.01}, {1.1, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0}},
                {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 0}}};
  const auto faces = find_faces(g);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_NEAR(faces[0].interior.x_m, 4.0 / 3, 1e-12);
  EXPECT_NEAR(faces[0].interior.y_m, 2.0 / 3, 1e-12);
}
