// The pipeline with a static map learned online (`--background online`) and
// with ego-motion (frames carrying the base's pose), on synthetic scans of the
// NIST cell at 25 Hz (two scanners per frame). The map's defaults
// (static_map.hpp): hit +0.9 per scan, occupied at 1.5 once positive for
// min_static_s 0.5 s, so an echo both scanners see is static 0.5 s (12.5
// frames) after its first frame; a track is confirmed by its third
// measurement, and deleted after coast_timeout_s 1 s missed (track_manager.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "ssm/core/base/config.hpp"

#include "cell/tracker_test_cell.hpp"
#include "ssm/core/tracking/leg_segmentation.hpp"
#include "ssm/core/tracking/tracker_pipeline.hpp"

using namespace ssm::core;

namespace {

constexpr TimeUs kT0 = 1'700'000'000'000'000;
constexpr TimeUs kDt = 40'000;

SynthScene person(Point2 c, double heading = 0.0) {
  SynthScene s;
  add_person(s, c, heading);
  return s;
}

std::unique_ptr<TrackerPipeline> make(const CellConfig& cell, const Background& bg, PipelineParams params = {}) {
  params.occlusion_every_n_frames = 0;
  return std::make_unique<TrackerPipeline>(cell, bg, params, core_clusterers().create("legs", params.cluster));
}

int confirmed(const TrackerPipeline& p) {
  int n = 0;
  for (const auto& t : p.tracks()) n += t.state != TrackState::tentative;
  return n;
}

const Track* nearest(const TrackerPipeline& p, Point2 c) {
  const Track* best = nullptr;
  for (const auto& t : p.tracks())
    if (!best || distance(t.kf.position(), c) < distance(best->kf.position(), c)) best = &t;
  return best;
}

TEST(OnlineBackground, TheCellsLegSizedPostsAreLearnedAndTheirTracksEnd) {
  const CellConfig cell = ssm::test::nist_cell();
  // The conveyor's four 5 cm legs and the two columns are inside the
  // protected area: with `none` they are foreground every frame and become tracks.
  auto none = make(cell, no_background(cell));
  for (int k = 0; k < 10; ++k) none->process(ssm::test::synth_frame(cell, SynthScene{}, kT0 + k * kDt));
  ASSERT_GE(confirmed(*none), 1);
  // Online: static from frame 13 (0.52 s after frame 0), so their echoes are
  // dropped from then on; their tracks (confirmed meanwhile, never moved like
  // a person) are unmeasured where the map now holds the static, and end in
  // that frame rather than coasting for coast_timeout_s.
  const Background online = online_background(cell);
  ASSERT_TRUE(online.online && online.none);
  auto pipe = make(cell, online);
  std::vector<int> static_points, ended, confirmed_tracks;
  for (int k = 0; k < 60; ++k) {
    const auto& out = pipe->process(ssm::test::synth_frame(cell, SynthScene{}, kT0 + k * kDt));
    static_points.push_back(out.static_points);
    ended.push_back(out.static_tracks_ended);
    confirmed_tracks.push_back(confirmed(*pipe));
  }
  EXPECT_EQ(static_points[12], 0);
  EXPECT_GT(static_points[13], 0);
  EXPECT_GE(confirmed_tracks[12], 1);
  EXPECT_EQ(ended[12], 0);
  EXPECT_GE(ended[13], confirmed_tracks[12]);
  EXPECT_EQ(confirmed_tracks[13], 0);
  EXPECT_EQ(pipe->process(ssm::test::synth_frame(cell, SynthScene{}, kT0 + 60 * kDt)).foreground_points, 0);
  EXPECT_EQ(confirmed(*pipe), 0);
  ASSERT_NE(pipe->static_map(), nullptr);
  EXPECT_TRUE(pipe->static_map()->occupied_near({0.8 - 0.05, 1.5}, kT0 + 60 * kDt));   // a conveyor leg's face
}

TEST(OnlineBackground, APersonWhoWalkedAndStopsIsNotAbsorbed) {
  const CellConfig cell = ssm::test::nist_cell();
  auto pipe = make(cell, online_background(cell));
  // Walks 1.5 m along +x at 1 m/s (38 frames), then stands 10 s (250 frames).
  int k = 0;
  for (; k <= 37; ++k) pipe->process(ssm::test::synth_frame(cell, person({-3.0 + 0.04 * k, -2.0}), kT0 + k * kDt));
  const Point2 stop{-3.0 + 0.04 * 37, -2.0};
  const Track* walker = nearest(*pipe, stop);
  ASSERT_NE(walker, nullptr);
  const int id = walker->id;
  EXPECT_TRUE(pipe->person_ids().count(id));   // moved more than person_travel_m (0.5 m)
  for (; k <= 37 + 250; ++k) pipe->process(ssm::test::synth_frame(cell, person(stop), kT0 + k * kDt));
  const Track* still = nearest(*pipe, stop);
  ASSERT_NE(still, nullptr);
  EXPECT_EQ(still->id, id);
  EXPECT_EQ(still->state, TrackState::confirmed);
  EXPECT_LT(distance(still->kf.position(), stop), 0.1);
  // Its echoes were never hits (within track_clearance_m of a person track).
  EXPECT_FALSE(pipe->static_map()->occupied_near(stop + Point2{-0.1, 0.0}, kT0 + k * kDt));
}

TEST(OnlineBackground, APersonStandingStillFromTheStartIsAbsorbed) {
  // The documented limit (tracker/README.md): a person who never moved
  // person_travel_m while tracked is static to the map like a post.
  const CellConfig cell = ssm::test::nist_cell();
  auto pipe = make(cell, online_background(cell));
  const Point2 c{-1.0, -2.0};
  // Tracked at first (confirmed by frame 2) ...
  for (int k = 0; k < 10; ++k) pipe->process(ssm::test::synth_frame(cell, person(c), kT0 + k * kDt));
  ASSERT_NE(nearest(*pipe, c), nullptr);
  EXPECT_EQ(nearest(*pipe, c)->state, TrackState::confirmed);
  // ... static from 0.5 s: its track, unmeasured where the map holds the
  // static, ends then (frame 13), as a post's does.
  for (int k = 10; k < 14; ++k) pipe->process(ssm::test::synth_frame(cell, person(c), kT0 + k * kDt));
  EXPECT_EQ(confirmed(*pipe), 0);
}

// A still leg pair at `world` (fixed frame) seen from a base that drives at
// 0.5 m/s and turns at 0.1 rad/s; the cell frame sits on the base at `mount`.
struct Drive {
  CellConfig cell = ssm::test::nist_cell();
  Background bg = ssm::test::empty_background(cell);
  Point2 world{0.5, -2.0};
  Pose2 mount{0.4, 0.1, 0.3};
  Pose2 base(int k) const { return {0.02 * k, 0.01 * k, 0.004 * k}; }
  Pose2 cell_in_fixed(int k) const { return compose(base(k), mount); }
  Frame frame(int k) const {
    return ssm::test::synth_frame(cell, person(inverse_transform(cell_in_fixed(k), world)), kT0 + k * kDt);
  }
};

TEST(EgoMotion, AStillPersonSeenFromAMovingBaseKeepsOneTrackFixedOverTheGround) {
  Drive d;
  PipelineParams params;
  params.cell_on_base = d.mount;
  auto pipe = make(d.cell, d.bg, params);
  EXPECT_EQ(pipe->process(d.frame(0), d.base(0)).ego_motion, EgoMotion::kFirstPose);
  for (int k = 1; k < 10; ++k) EXPECT_EQ(pipe->process(d.frame(k), d.base(k)).ego_motion, EgoMotion::kCompensated);
  ASSERT_EQ(confirmed(*pipe), 1);
  const int id = nearest(*pipe, inverse_transform(d.cell_in_fixed(9), d.world))->id;
  for (int k = 10; k < 75; ++k) pipe->process(d.frame(k), d.base(k));   // 3 s: 1.5 m and 17 deg
  ASSERT_EQ(confirmed(*pipe), 1);
  const Track* t = nearest(*pipe, inverse_transform(d.cell_in_fixed(74), d.world));
  EXPECT_EQ(t->id, id);
  // Published in the cell frame; mapped through the base's pose it is where the person stands.
  EXPECT_LT(distance(transform(d.cell_in_fixed(74), t->kf.position()), d.world), 0.05);
  // Its velocity is over the ground: still (without compensation it would be
  // the base's motion seen from the cell, about 0.6 m/s: the control below).
  EXPECT_LT(std::hypot(t->kf.x()(2), t->kf.x()(3)), 0.1);

  auto uncompensated = make(d.cell, d.bg, params);
  for (int k = 0; k < 75; ++k) EXPECT_EQ(uncompensated->process(d.frame(k)).ego_motion, EgoMotion::kNoPose);
  const Track* u = nearest(*uncompensated, inverse_transform(d.cell_in_fixed(74), d.world));
  ASSERT_NE(u, nullptr);
  EXPECT_GT(std::hypot(u->kf.x()(2), u->kf.x()(3)), 0.3);
}

TEST(EgoMotion, AFrameWithoutAPoseIsNotCompensatedAndTheNextPoseStartsOver) {
  Drive d;
  PipelineParams params;
  params.cell_on_base = d.mount;
  auto pipe = make(d.cell, d.bg, params);
  EXPECT_EQ(pipe->process(d.frame(0), d.base(0)).ego_motion, EgoMotion::kFirstPose);
  EXPECT_EQ(pipe->process(d.frame(1), d.base(1)).ego_motion, EgoMotion::kCompensated);
  EXPECT_EQ(pipe->process(d.frame(2)).ego_motion, EgoMotion::kNoPose);
  EXPECT_EQ(pipe->process(d.frame(3), Pose2{NAN, 0.0, 0.0}).ego_motion, EgoMotion::kNoPose);   // NaN: no pose
  EXPECT_EQ(pipe->process(d.frame(4), d.base(4)).ego_motion, EgoMotion::kFirstPose);
  EXPECT_EQ(pipe->process(d.frame(5), d.base(5)).ego_motion, EgoMotion::kCompensated);
}

TEST(OnlineBackground, BadStaticMapParametersAreRefusedByKey) {
  const CellConfig cell = ssm::test::nist_cell();
  PipelineParams params;
  params.static_map.cell_size_m = -0.1;
  try {
    make(cell, online_background(cell), params);
    FAIL() << "expected a ConfigError";
  } catch (const ssm::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("static_map.cell_size_m"), std::string::npos) << e.what();
  }
  // `none` does not use the map: its parameters are not checked.
  EXPECT_NO_THROW(make(cell, no_background(cell), params));
}

}  // namespace

namespace {

// A forest that knows this cell's people from its posts by size alone: arcs
// of radius 0.058-0.08 m (the simulated legs are 0.06 m) are legs; arcs of
// 0.02-0.052 m (the conveyor's legs are 0.05 m) or 0.09-0.4 m (the columns)
// and flat boards are not.
// Real models are trained on real scans (tools/ssm_train_legs).
std::shared_ptr<const LegClassifier> size_classifier() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> leg_r(0.058, 0.08), post_r(0.02, 0.052), big_r(0.09, 0.4),
      range(1.0, 6.0), width(0.1, 0.4), span(0.5, 0.95);
  std::uniform_int_distribution<int> count(3, 20);
  // What a scanner sees of a circle: `n` echoes over the part facing it.
  const auto arc = [&](double r) {
    const double cx = range(rng), half = M_PI * span(rng) / 2;
    const int n = count(rng);
    std::vector<Point2> pts;
    for (int i = 0; i < n; ++i) {
      const double a = M_PI - half + 2 * half * i / (n - 1);
      pts.push_back({cx + r * std::cos(a), r * std::sin(a)});
    }
    return leg_features(pts, {0.0, 0.0});
  };
  std::vector<LegFeatures> legs, others;
  for (int i = 0; i < 400; ++i) {
    legs.push_back(arc(leg_r(rng)));
    others.push_back(arc(post_r(rng)));
    others.push_back(arc(big_r(rng)));
    const double x = range(rng), w = width(rng);
    const int n = count(rng);
    std::vector<Point2> board;
    for (int j = 0; j < n; ++j) board.push_back({x, -w / 2 + w * j / (n - 1)});
    others.push_back(leg_features(board, {0.0, 0.0}));
  }
  return std::make_shared<const LegClassifier>(LegClassifier::train(legs, others));
}

}  // namespace

TEST(OnlineBackground, LegsTheClassifierIsSureOfAreNeverLearnedPostsStillAre) {
  // The case above with a classifier: the still person's legs shield their
  // echoes from the map (shield_leg_probability), so their track is never
  // absorbed; the conveyor's legs, which the classifier doubts, are learned
  // and their tracks end as before.
  const CellConfig cell = ssm::test::nist_cell();
  PipelineParams params;
  params.legs.classifier = size_classifier();
  params.legs.min_leg_probability = 0.0;
  params.legs.shield_leg_probability = 0.5;
  auto pipe = make(cell, online_background(cell), params);
  const Point2 c{-1.0, -2.0};
  double min_p = 1.0;
  for (int k = 0; k < 100; ++k) {
    const auto& out = pipe->process(ssm::test::synth_frame(cell, person(c), kT0 + k * kDt));
    for (const Leg& l : out.legs)
      if (distance(l.centre, c) < 0.3) min_p = std::min(min_p, l.probability);
  }
  EXPECT_GE(min_p, 0.5);
  const Track* t = nearest(*pipe, c);
  ASSERT_NE(t, nullptr);
  EXPECT_LT(distance(t->kf.position(), c), 0.1);
  EXPECT_EQ(t->state, TrackState::confirmed);
  EXPECT_EQ(confirmed(*pipe), 1);   // the person's only: the posts' tracks ended
  EXPECT_TRUE(pipe->person_ids().count(t->id));   // found by sure legs in >= person_sure_frames (3) frames
  EXPECT_FALSE(pipe->static_map()->occupied_near(c + Point2{0.0, 0.1}, kT0 + 100 * kDt));
  EXPECT_TRUE(pipe->static_map()->occupied_near({0.8 - 0.05, 1.5}, kT0 + 100 * kDt));
}

TEST(OnlineBackground, LegsLessProbableThanTheMinimumAreNoLegs) {
  const CellConfig cell = ssm::test::nist_cell();
  PipelineParams params;
  params.legs.classifier = size_classifier();
  params.legs.min_leg_probability = 0.5;
  auto pipe = make(cell, no_background(cell), params);
  const auto& out = pipe->process(ssm::test::synth_frame(cell, person({-1.0, -2.0}), kT0));
  // Only the person's two legs are left of every cluster (the posts, the columns).
  ASSERT_EQ(out.legs.size(), 2u);
  // The 4 conveyor legs and 2 columns, each seen by at least one scanner, were refused.
  EXPECT_GE(out.legs_below_probability, 6);
  EXPECT_EQ(out.legs_sure, 0);   // shield_leg_probability left at 1.0: only a unanimous forest is that sure
  for (const Leg& l : out.legs) {
    EXPECT_LT(distance(l.centre, {-1.0, -2.0}), 0.2);
    EXPECT_GE(l.probability, 0.5);
  }
}

TEST(OnlineBackground, APersonWhoStoodOutsideTheAreaAndWalksInIsTrackedWithTheClassifier) {
  // Standing 1 s outside the protected area (y < -4.5), then walking in at
  // 1 m/s, with a map that takes one echo as static at once and looks 0.3 m
  // around (the tuning for a moving base, tools/leg_benchmark/static_map.yaml).
  // Without a classifier the map learns them outside (no track, no shield
  // there) and, 4 cm a frame, every new echo is next to the last ones: they
  // stay static as they walk in. With one, their legs are found in the whole
  // scan and shield the map before they enter.
  const CellConfig cell = ssm::test::nist_cell();
  const auto at = [](int k) { return Point2{-1.0, k < 25 ? -5.5 : -5.5 + 0.04 * (k - 25)}; };
  const auto run = [&](PipelineParams params) {
    params.static_map.hit_log_odds = 2.0;
    params.static_map.occupied_log_odds = 0.8;
    params.static_map.query_radius_m = 0.3;
    params.static_map.track_clearance_m = 0.3;
    params.static_map.min_static_s = 0.0;
    auto pipe = make(cell, online_background(cell), params);
    for (int k = 0; k < 90; ++k) pipe->process(ssm::test::synth_frame(cell, person(at(k)), kT0 + k * kDt));
    const Track* t = nearest(*pipe, at(89));   // (-1, -2.94): 1.56 m inside
    return t && t->state != TrackState::tentative && distance(t->kf.position(), at(89)) < 0.2;
  };
  EXPECT_FALSE(run(PipelineParams{}));
  PipelineParams with;
  with.legs.classifier = size_classifier();
  with.legs.shield_leg_probability = 0.5;
  EXPECT_TRUE(run(with));
}
