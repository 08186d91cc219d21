#include "ssm/core/tracking/track_manager.hpp"

#include <gtest/gtest.h>

using namespace ssm::core;

namespace {
constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr TimeUs kDt = 40'000;
Human at(double x, double y) { return {{x, y}, 0.25, 2}; }
}  // namespace

TEST(TrackManager, ConfirmedAfterMHitsOfN) {
  TrackParams p;
  p.confirm_hits = 3;
  p.confirm_window = 5;
  TrackManager tm(p);
  tm.update({at(1, 1)}, kT0);
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_EQ(tm.tracks()[0].state, TrackState::tentative);
  tm.update({at(1, 1)}, kT0 + kDt);
  EXPECT_EQ(tm.tracks()[0].state, TrackState::tentative);
  tm.update({at(1, 1)}, kT0 + 2 * kDt);
  EXPECT_EQ(tm.tracks()[0].state, TrackState::confirmed);
  EXPECT_EQ(tm.tracks()[0].id, 1);
}

TEST(TrackManager, TentativeThatMissesIsDeleted) {
  TrackParams p;
  p.tentative_timeout_s = 0.1;
  TrackManager tm(p);
  tm.update({at(1, 1)}, kT0);
  tm.update({}, kT0 + kDt);
  tm.update({}, kT0 + 2 * kDt);
  EXPECT_EQ(tm.tracks().size(), 1u);   // 80 ms unseen
  tm.update({}, kT0 + 3 * kDt);
  EXPECT_TRUE(tm.tracks().empty());    // 120 ms > 100 ms
}

TEST(TrackManager, CoastsThenDeletedAfterTimeout) {
  TrackParams p;
  p.coast_timeout_s = 0.5;
  TrackManager tm(p);
  TimeUs t = kT0;
  for (int i = 0; i < 5; ++i, t += kDt) tm.update({at(0.04 * i, 0)}, t);
  ASSERT_EQ(tm.tracks()[0].state, TrackState::confirmed);
  const TimeUs last = t - kDt;
  tm.update({}, t);
  EXPECT_EQ(tm.tracks()[0].state, TrackState::coasting);
  EXPECT_EQ(tm.tracks()[0].leg_count, 0);
  tm.update({}, last + 480'000);
  ASSERT_EQ(tm.tracks().size(), 1u);
  tm.update({}, last + 520'000);
  EXPECT_TRUE(tm.tracks().empty());
}

TEST(TrackManager, FarMeasurementStartsANewTrackAndOldStampIsIgnored) {
  TrackManager tm(TrackParams{});
  tm.update({at(0, 0)}, kT0);
  tm.update({at(3, 0)}, kT0 + kDt);
  ASSERT_EQ(tm.tracks().size(), 2u);
  EXPECT_EQ(tm.tracks()[1].id, 2);
  EXPECT_FALSE(tm.update({at(0, 0)}, kT0 + kDt));
  EXPECT_FALSE(tm.update({at(0, 0)}, kT0));
}

TEST(TrackManager, GlobalAssignmentKeepsIdentities) {
  // Two tracks 0.5 m apart moving towards each other; nearest-first matching
  // would still work here, so check the harder case: a measurement between
  // them goes to the track whose prediction it fits, not to whichever comes first.
  TrackParams p;
  p.confirm_hits = 1;
  TrackManager tm(p);
  TimeUs t = kT0;
  for (int i = 0; i < 10; ++i, t += kDt) tm.update({at(0.04 * i, 0), at(2.0 - 0.04 * i, 0.3)}, t);
  const int left_id = tm.tracks()[0].id;
  const int right_id = tm.tracks()[1].id;
  for (int i = 10; i < 40; ++i, t += kDt) tm.update({at(2.0 - 0.04 * i, 0.3), at(0.04 * i, 0)}, t);
  ASSERT_EQ(tm.tracks().size(), 2u);
  for (const auto& tr : tm.tracks()) {
    if (tr.id == left_id) EXPECT_GT(tr.kf.velocity().vx_m_s, 0.8);
    else if (tr.id == right_id) EXPECT_LT(tr.kf.velocity().vx_m_s, -0.8);
    else ADD_FAILURE() << "new track id " << tr.id;
  }
}
