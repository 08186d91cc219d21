#include "ssm/core/tracking/leg_segmentation.hpp"

#include <gtest/gtest.h>

using namespace ssm::core;

namespace {
ForegroundFrame frame(std::initializer_list<std::tuple<int, int, float>> pts) {
  ForegroundFrame f;
  for (auto [scanner, beam, r] : pts) {
    ForegroundPoint p;
    p.scanner = scanner;
    p.beam = beam;
    p.range_m = r;
    f.points.push_back(p);
  }
  return f;
}
}  // namespace

TEST(LegSegmentation, RangeJumpGapAndScannerStartComponents) {
  ClusterParams p;
  p.jump_m = 0.08;
  p.max_gap_beams = 1;
  const auto f = frame({{0, 10, 2.00f}, {0, 11, 2.02f}, {0, 12, 2.05f},   // one leg
                        {0, 13, 2.50f}, {0, 14, 2.51f},                   // jump 0.45: new
                        {0, 16, 2.52f},                                   // one beam gap: same
                        {0, 19, 2.52f},                                   // two-beam gap: new
                        {1, 20, 2.52f}});                                 // other scanner: new
  Clusters c;
  segment_scan_order(f, p, c);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c[1], (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(c[2], (std::vector<int>{6}));
  EXPECT_EQ(c[3], (std::vector<int>{7}));
}

TEST(LegSegmentation, RegistryCreatesByNameAndNamesTheKnownOnes) {
  const ClustererRegistry r = core_clusterers();
  EXPECT_TRUE(r.has("legs"));
  EXPECT_EQ(r.create("legs", {})->name(), "legs");
  try {
    r.create("nope", {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: legs"), std::string::npos);
  }
}
