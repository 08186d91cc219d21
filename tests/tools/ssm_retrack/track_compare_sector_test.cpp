// track_compare's --sector: truth and tracks outside a bearing sector are not
// scored (the public leg-tracker benchmark's general-tracking rule).
#include <gtest/gtest.h>

#include "track_compare.hpp"

namespace {

using namespace ssm;

// Bearings by hand: (1, 0) 0 deg; (1, 1) 45; (0, 1) 90; (-1, 0) 180;
// (1, -1) -45; (0.2, -1) -78.7; (0.1, -1) -84.3.
TEST(TrackCompareSector, KeepsWhatLiesWithinTheBearings) {
  core::MotFrame f;
  f.truth = {{1, {1, 0}}, {2, {1, 1}}, {3, {0, 1}}, {4, {1, -1}}, {5, {0.1, -1}}};
  f.hypotheses = {{10, {-1, 0}}, {11, {0.2, -1}}, {12, {1, 0.2}}};
  tools::keep_in_sector(f, -80.0, 12.0);
  ASSERT_EQ(f.truth.size(), 2u);
  EXPECT_EQ(f.truth[0].id, 1);
  EXPECT_EQ(f.truth[1].id, 4);
  ASSERT_EQ(f.hypotheses.size(), 2u);   // (0.2, -1) at -78.7 in, (1, 0.2) at 11.3 in, (-1, 0) out
  EXPECT_EQ(f.hypotheses[0].id, 11);
  EXPECT_EQ(f.hypotheses[1].id, 12);
}

TEST(TrackCompareSector, TheBoundsThemselvesAreInside) {
  core::MotFrame f;
  f.truth = {{1, {1, 1}}, {2, {0, 1}}};
  tools::keep_in_sector(f, 45.0, 90.0);
  EXPECT_EQ(f.truth.size(), 2u);
}

}  // namespace
