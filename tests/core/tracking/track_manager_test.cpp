// TrackManager on legs given directly (no scans): association through the
// gait, births, the time-based life cycle and misses only where visible.
#include "ssm/core/tracking/track_manager.hpp"

#include <gtest/gtest.h>

#include "walker_test_util.hpp"

using namespace ssm::core;
using ssm::test::legs_of;
using ssm::test::Walker;

namespace {
constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr TimeUs kDt = 40'000;   // 25 Hz
Leg leg(double x, double y, double width = 0.1) { return {{x, y}, width, 8}; }
// A standing person: legs 0.2 m apart across x.
std::vector<Leg> standing(double x, double y) { return {leg(x, y - 0.1), leg(x, y + 0.1)}; }
TimeUs at_s(double t_s) { return kT0 + s_to_us(t_s); }
}  // namespace

TEST(TrackManager, ConfirmedAfterHitsAndTimeNotFrameCount) {
  TrackParams p;
  p.confirm_hits = 3;
  p.confirm_s = 0.1;
  {
    // 25 Hz: the third measurement is at 80 ms < 100 ms, the fourth at 120 ms confirms.
    TrackManager tm(p);
    for (int k = 0; k < 3; ++k) tm.update(standing(1, 1), kT0 + k * kDt);
    ASSERT_EQ(tm.tracks().size(), 1u);
    EXPECT_EQ(tm.tracks()[0].state, TrackState::tentative);
    tm.update(standing(1, 1), kT0 + 3 * kDt);
    EXPECT_EQ(tm.tracks()[0].state, TrackState::confirmed);
    EXPECT_EQ(tm.tracks()[0].id, 1);
  }
  {
    // Per-scan frames at 100 Hz: 10 measurements at 0..90 ms are not enough, the one at 100 ms is.
    TrackManager tm(p);
    for (int k = 0; k < 10; ++k) tm.update(standing(1, 1), kT0 + k * 10'000);
    EXPECT_EQ(tm.tracks()[0].state, TrackState::tentative);
    tm.update(standing(1, 1), kT0 + 100'000);
    EXPECT_EQ(tm.tracks()[0].state, TrackState::confirmed);
  }
}

TEST(TrackManager, TentativeThatMissesIsDeleted) {
  TrackParams p;
  p.tentative_timeout_s = 0.1;
  TrackManager tm(p);
  tm.update(standing(1, 1), kT0);
  tm.update({}, kT0 + kDt);
  tm.update({}, kT0 + 2 * kDt);
  EXPECT_EQ(tm.tracks().size(), 1u);   // missed for 80 ms
  tm.update({}, kT0 + 3 * kDt);
  EXPECT_TRUE(tm.tracks().empty());    // 120 ms > 100 ms
}

TEST(TrackManager, CoastsThenDeletedAfterTimeout) {
  TrackParams p;
  p.coast_timeout_s = 0.5;
  TrackManager tm(p);
  TimeUs t = kT0;
  for (int i = 0; i < 5; ++i, t += kDt) tm.update(standing(0.04 * i, 0), t);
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

TEST(TrackManager, OldStampIsIgnoredAndAnEqualOneIsAnotherFrameOfTheSameInstant) {
  TrackManager tm(TrackParams{});
  tm.update(standing(0, 0), kT0);
  tm.update(standing(0, 0), kT0 + kDt);
  EXPECT_FALSE(tm.update(standing(0, 0), kT0));
  EXPECT_TRUE(tm.update(standing(0, 0), kT0 + kDt));   // a second scanner's scan, same stamp
  EXPECT_EQ(tm.tracks().size(), 1u);
  EXPECT_EQ(tm.tracks()[0].hits, 3);
}

TEST(TrackManager, HiddenTrackIsNotMissedButItsCovarianceGrows) {
  TrackParams p;
  p.coast_timeout_s = 0.5;
  p.hidden_timeout_s = 2.0;
  p.coast_after_s = 0.2;
  TrackManager tm(p);
  TimeUs t = kT0;
  for (int i = 0; i < 5; ++i, t += kDt) tm.update(standing(1, 1), t);
  ASSERT_EQ(tm.tracks()[0].state, TrackState::confirmed);
  const TimeUs last = t - kDt;
  const double var0 = tm.tracks()[0].kf.position_var_m2();
  const VisibilityTest hidden = [](Point2) { return Sight::hidden; };
  // 1.5 s with no scan able to see it: three times the coast timeout, still there.
  for (; t <= last + 1'500'000; t += kDt) tm.update({}, t, hidden);
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_DOUBLE_EQ(tm.tracks()[0].missed_s, 0.0);
  EXPECT_EQ(tm.tracks()[0].state, TrackState::coasting);   // unmeasured > coast_after_s
  // Variance grows like the integrated white acceleration: at least 1.0 x 1.5^2 (initial
  // velocity variance after the short start) -- far above the 5 cm of a measured track.
  EXPECT_GT(tm.tracks()[0].kf.position_var_m2(), 100.0 * var0);
  // Unmeasured for more than hidden_timeout_s (2 s), hidden or not: deleted.
  tm.update({}, last + 2'040'000, hidden);
  EXPECT_TRUE(tm.tracks().empty());
}

TEST(TrackManager, MissesCountOnlyTimeWhenAScanCouldSeeTheTrack) {
  // Per-scan frames every 20 ms alternate between a scanner that sees the
  // place (in view) and one that cannot (the first one's scan still current:
  // held); the person has left. Missed time runs frame to frame while a current
  // scan could see the place: 0.5 s of misses take 0.5 s, not 0.25 s (only the
  // in-view frames) nor 1 s. Then the place is hidden from every scan: no time runs.
  TrackParams p;
  p.coast_timeout_s = 0.5;
  TrackManager tm(p);
  TimeUs t = kT0;
  for (int i = 0; i < 8; ++i, t += 20'000) tm.update(standing(1, 1), t);
  ASSERT_EQ(tm.tracks()[0].state, TrackState::confirmed);
  const TimeUs last = t - 20'000;
  bool in_view = true;
  const VisibilityTest alternate = [&](Point2) { return in_view ? Sight::in_view : Sight::held; };
  tm.update({}, t, alternate);   // +20 ms, in view: coasting at once
  EXPECT_EQ(tm.tracks()[0].state, TrackState::coasting);
  for (t += 20'000, in_view = false; t <= last + 300'000; t += 20'000, in_view = !in_view)
    tm.update({}, t, alternate);
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_NEAR(tm.tracks()[0].missed_s, 0.30, 1e-9);
  const VisibilityTest hidden = [](Point2) { return Sight::hidden; };
  for (; t <= last + 1'300'000; t += 20'000) tm.update({}, t, hidden);
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_NEAR(tm.tracks()[0].missed_s, 0.30, 1e-9);
  // In view again: the first frame counts only its 20 ms, the hidden second not.
  for (; t <= last + 1'480'000; t += 20'000) tm.update({}, t, alternate);
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_NEAR(tm.tracks()[0].missed_s, 0.48, 1e-9);
  tm.update({}, t, alternate);
  tm.update({}, t + 20'000, alternate);   // 0.52 s > 0.5 s
  EXPECT_TRUE(tm.tracks().empty());
}

TEST(TrackManager, StanceLegHiddenForThreeScansKeepsTheIdAndTheCentre) {
  // 10 Hz scans of a 1.4 m/s walker; from 3.0 s foot 1 is hidden for 3 scans
  // (behind foot 0 from the scanner). The centre estimate uses foot 1's
  // remembered position, so it stays near the true centre: within 0.1 m, where
  // using the lone foot would put it up to half a step (0.35 m) off.
  TrackManager tm(TrackParams{});
  const Walker w{{-3, 0}, {1.4, 0}};
  for (int k = 0; k < 30; ++k) tm.update(legs_of(w.feet(k * 0.1)), at_s(k * 0.1));
  ASSERT_EQ(tm.tracks().size(), 1u);
  const int id = tm.tracks()[0].id;
  for (int k = 30; k < 33; ++k) {
    const double t = k * 0.1;
    tm.update({{w.feet(t)[0], 0.1, 8}}, at_s(t));
    ASSERT_EQ(tm.tracks().size(), 1u) << k;
    EXPECT_EQ(tm.tracks()[0].id, id);
    EXPECT_EQ(tm.tracks()[0].leg_count, 1);
    EXPECT_NE(tm.tracks()[0].state, TrackState::coasting);
    EXPECT_LT(distance(tm.tracks()[0].kf.position(), w.centre(t)), 0.1) << k;
  }
  for (int k = 33; k < 40; ++k) tm.update(legs_of(w.feet(k * 0.1)), at_s(k * 0.1));
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_EQ(tm.tracks()[0].id, id);
  EXPECT_LT(distance(tm.tracks()[0].kf.position(), w.centre(3.9)), 0.05);
}

TEST(TrackManager, WalkerAtTwoMetresPerSecondIsTrackedWithin10cm) {
  // 2.0 m/s, 0.9 m steps (walk ratio: sqrt(2.0 x 0.39)), scans at 25 Hz. After
  // 1 s the filter has converged: the centre within 0.1 m and the speed within
  // 0.2 m/s at every scan for the next 3 s, one track all along.
  TrackManager tm(TrackParams{});
  const Walker w{{-4, -1}, {2.0, 0}, 0.9};
  for (int k = 0; k < 25; ++k) tm.update(legs_of(w.feet(k * 0.04)), at_s(k * 0.04));
  ASSERT_EQ(tm.tracks().size(), 1u);
  const int id = tm.tracks()[0].id;
  for (int k = 25; k < 100; ++k) {
    const double t = k * 0.04;
    tm.update(legs_of(w.feet(t)), at_s(t));
    ASSERT_EQ(tm.tracks().size(), 1u) << k;
    const Track& tr = tm.tracks()[0];
    EXPECT_EQ(tr.id, id);
    EXPECT_EQ(tr.state, TrackState::confirmed);
    EXPECT_LT(distance(tr.kf.position(), w.centre(t)), 0.1) << k;
    EXPECT_NEAR(tr.kf.velocity().vx_m_s, 2.0, 0.2) << k;
  }
}

TEST(TrackManager, TwoWalkersSideBySideHalfAMetreApartStayTwoTracks) {
  // In step (the worst case: each foot of one is always level with a foot of
  // the other), 0.5 m apart across the walk, 1.4 m/s for 5 s at 25 Hz. They
  // come into view with their feet level (t0 half a step before: a0 = 0), so
  // each one's feet (0.2 m apart) pair closer than across the two (0.3 m).
  TrackManager tm(TrackParams{});
  const Walker a{{-3.5, 0.25}, {1.4, 0}, 0.7, 0.2, -0.25}, b{{-3.5, -0.25}, {1.4, 0}, 0.7, 0.2, -0.25};
  int id_a = 0, id_b = 0;
  for (int k = 0; k < 125; ++k) {
    const double t = k * 0.04;
    std::vector<Leg> legs = legs_of(a.feet(t));
    for (const auto& l : legs_of(b.feet(t))) legs.push_back(l);
    tm.update(legs, at_s(t));
    if (k < 5) continue;
    ASSERT_EQ(tm.tracks().size(), 2u) << k;
    for (const auto& tr : tm.tracks()) {
      const bool is_a = distance(tr.kf.position(), a.centre(t)) < distance(tr.kf.position(), b.centre(t));
      int& id = is_a ? id_a : id_b;
      if (id == 0) id = tr.id;
      EXPECT_EQ(tr.id, id) << k;
      EXPECT_LT(distance(tr.kf.position(), is_a ? a.centre(t) : b.centre(t)), 0.1) << k;
    }
  }
  EXPECT_NE(id_a, id_b);
}

TEST(TrackManager, StandingPersonWithWideStanceIsNotSplit) {
  // Legs 0.55 m apart (feet wide apart), each one alone in some frames (the
  // other behind it): one track for 20 s, never a second one.
  TrackManager tm(TrackParams{});
  for (int k = 0; k < 500; ++k) {
    std::vector<Leg> legs{leg(1.0, -0.275), leg(1.0, 0.275)};
    if (k % 7 == 3) legs.pop_back();
    if (k % 11 == 5) legs.erase(legs.begin());
    tm.update(legs, kT0 + k * kDt);
    ASSERT_EQ(tm.tracks().size(), 1u) << k;
    ASSERT_EQ(tm.tracks()[0].id, 1);
  }
  EXPECT_EQ(tm.tracks()[0].state, TrackState::confirmed);
  EXPECT_LT(distance(tm.tracks()[0].kf.position(), {1.0, 0.0}), 0.05);
}

TEST(TrackManager, NoTrackIsBornWithinAPersonsReach) {
  TrackManager tm(TrackParams{});
  TimeUs t = kT0;
  for (int i = 0; i < 10; ++i, t += kDt) tm.update(standing(0, 0), t);
  ASSERT_EQ(tm.tracks().size(), 1u);
  // A third leg-like blob 0.7 m from the person (a bag, the same person's leg
  // reaching out): beyond the leg gate, but inside lone_birth_exclusion_m (1.0 m).
  auto with = [&](std::vector<Leg> extra) {
    std::vector<Leg> legs = standing(0, 0);
    legs.insert(legs.end(), extra.begin(), extra.end());
    return legs;
  };
  for (int i = 0; i < 10; ++i, t += kDt) tm.update(with({leg(0.7, 0)}), t);
  EXPECT_EQ(tm.tracks().size(), 1u);
  // A lone leg 1.3 m away is somebody else; so is a pair of legs 0.6 m away.
  tm.update(with({leg(1.3, 0)}), t);
  EXPECT_EQ(tm.tracks().size(), 2u);
  TrackManager tm2(TrackParams{});
  for (int i = 0; i < 10; ++i, t += kDt) tm2.update(standing(0, 0), t);
  tm2.update(with({leg(0.6, -0.1), leg(0.6, 0.1)}), t);
  EXPECT_EQ(tm2.tracks().size(), 2u);
}

TEST(TrackManager, PeoplePassingKeepTheirIdentities) {
  // Opposite directions at 1.4 m/s, 0.6 m apart across the walk, passing at t = 2 s.
  TrackManager tm(TrackParams{});
  const Walker a{{-2.8, 0.3}, {1.4, 0}}, b{{2.8, -0.3}, {-1.4, 0}};
  int id_a = 0, id_b = 0;
  for (int k = 0; k < 100; ++k) {
    const double t = k * 0.04;
    std::vector<Leg> legs = legs_of(a.feet(t));
    for (const auto& l : legs_of(b.feet(t))) legs.push_back(l);
    tm.update(legs, at_s(t));
    if (k == 10) {
      ASSERT_EQ(tm.tracks().size(), 2u);
      for (const auto& tr : tm.tracks()) (tr.kf.position().x_m < 0 ? id_a : id_b) = tr.id;
    }
  }
  ASSERT_EQ(tm.tracks().size(), 2u);
  for (const auto& tr : tm.tracks()) {
    if (tr.id == id_a) {
      EXPECT_GT(tr.kf.velocity().vx_m_s, 1.2);
      EXPECT_LT(distance(tr.kf.position(), a.centre(3.96)), 0.1);
    } else if (tr.id == id_b) {
      EXPECT_LT(tr.kf.velocity().vx_m_s, -1.2);
    } else {
      ADD_FAILURE() << "new track id " << tr.id;
    }
  }
}

TEST(TrackManager, PeopleStandingSideBySideAreBornFromTheirOwnFeet) {
  // Centres (0, 0.7) and (-0.2, 1.2), feet 0.3 m apart across: the inner feet
  // (0, 0.85) and (-0.2, 1.05) are 0.283 m apart, closer than either person's
  // own (0.3 m). Closest first would pair them and leave the outer feet
  // (0.825 m apart, beyond max_leg_separation_m 0.8) alone: one track between
  // the two. Least total: own pairs 0.3 + 0.3 = 0.6 < 0.283 + 2 x 0.4 (two lone).
  TrackManager tm(TrackParams{});
  tm.update({leg(0, 0.55), leg(0, 0.85), leg(-0.2, 1.05), leg(-0.2, 1.35)}, kT0);
  ASSERT_EQ(tm.tracks().size(), 2u);
  EXPECT_LT(distance(tm.tracks()[0].kf.position(), {0, 0.7}), 1e-9);
  EXPECT_LT(distance(tm.tracks()[1].kf.position(), {-0.2, 1.2}), 1e-9);
}

TEST(TrackManager, AFootLandingAStepAheadIsTheTracksSecondLeg) {
  // Standing at the origin, then one foot lands 1.0 m ahead while the other
  // stays: beyond the centre's gate (0.55 m + 3 sigma, sigma ~ 2 cm) but within
  // step_reach_m (1.2 m) of the standing foot. Still one track, with both legs.
  TrackManager tm(TrackParams{});
  TimeUs t = kT0;
  for (int i = 0; i < 10; ++i, t += kDt) tm.update(standing(0, 0), t);
  tm.update({leg(0, -0.1), leg(1.0, 0.1)}, t);
  ASSERT_EQ(tm.tracks().size(), 1u);
  EXPECT_EQ(tm.tracks()[0].leg_count, 2);
  // Moved towards the legs' mean (0.5) by the gain of a settled filter (~1/3).
  EXPECT_GT(tm.tracks()[0].kf.position().x_m, 0.1);
  EXPECT_LT(tm.tracks()[0].kf.position().x_m, 0.5);
}

TEST(TrackManager, AWalkersGaitIsRecognisedAPushedMannequinsIsNot) {
  // 25 Hz, 2 s. The test walker (1.4 m/s, one foot always standing) is
  // walking (gait.hpp) once a foot has stood 0.12 s while the body moved; its
  // centre, the feet's mean (exact for this walker), is tracked within 5 cm.
  // A rigid leg pair pushed at 1 m/s never has a standing leg: not walking,
  // its centre measured with meas_var_m2 (the gait's variance is larger).
  const TrackParams p;
  TrackManager walker(p), mannequin(p);
  const Walker w{{-3, 0}, {1.4, 0}};
  for (int k = 0; k <= 50; ++k) {
    const double t = k * 0.04;
    walker.update(legs_of(w.feet(t)), at_s(t));
    mannequin.update(standing(-3.0 + t, 2.0), at_s(t));
  }
  ASSERT_EQ(walker.tracks().size(), 1u);
  ASSERT_EQ(mannequin.tracks().size(), 1u);
  EXPECT_TRUE(walking(walker.tracks()[0].gait, at_s(2.0), p.gait));
  EXPECT_FALSE(walking(mannequin.tracks()[0].gait, at_s(2.0), p.gait));
  EXPECT_LT(distance(walker.tracks()[0].kf.position(), w.centre(2.0)), 0.05);
  EXPECT_LT(distance(mannequin.tracks()[0].kf.position(), Point2{-1.0, 2.0}), 0.05);
}

TEST(TrackManager, AFootHiddenAsItLandsStaysWhereItLanded) {
  // The inner foot of a walker beside another is hidden from both scanners
  // (tracker/README.md, "Gait"). 1.2 m/s, 0.6 m steps (0.5 s each), 25 Hz,
  // both feet seen until foot 1 lands at 2.5 s: it is seen once more at
  // 2.52 s, 5 cm on from 2.48 s (so not yet known to stand) and 0.28 m ahead
  // of the centre, then hidden. Landing there, it stands until foot 0 lands
  // at 3.0 s, so the centre from foot 0 and it is the true one. Moved on with
  // the body's speed instead, it would run ahead of foot 0's swing, the
  // centre with it, and the speed would follow (before 2.96 s, 1.6 m/s and
  // more than 0.2 m off, growing).
  TrackManager tm(TrackParams{});
  const Walker w{{-3, 0}, {1.2, 0}, 0.6};
  for (int k = 0; k <= 63; ++k) tm.update(legs_of(w.feet(k * 0.04)), at_s(k * 0.04));
  ASSERT_EQ(tm.tracks().size(), 1u);
  const int id = tm.tracks()[0].id;
  for (int k = 64; k < 75; ++k) {   // 2.56 s to 2.96 s: foot 0 swings past the hidden one
    const double t = k * 0.04;
    tm.update({{w.feet(t)[0], 0.1, 8}}, at_s(t));
    ASSERT_EQ(tm.tracks().size(), 1u) << k;
    const Track& tr = tm.tracks()[0];
    EXPECT_EQ(tr.id, id);
    EXPECT_LT(distance(tr.kf.position(), w.centre(t)), 0.06) << k;
    EXPECT_NEAR(tr.kf.velocity().vx_m_s, 1.2, 0.25) << k;
  }
}
