// The gait record of a track's legs: standing and swinging feet, where a
// hidden foot is, and whether a person walks. Legs given directly; expected
// values worked by hand from the rules in gait.hpp.
#include "ssm/core/tracking/gait.hpp"

#include <gtest/gtest.h>

using namespace ssm::core;

namespace {
constexpr TimeUs kT0 = 1'700'000'000'000'000;
TimeUs at_ms(int ms) { return kT0 + 1000 * static_cast<TimeUs>(ms); }

struct Legs {
  GaitState g;
  std::array<Point2, 2> at{};
  std::array<TimeUs, 2> seen{};
  void see(int k, Point2 p, int ms, Point2 centre, Velocity2 v, const GaitParams& params = {}) {
    observe_leg(g, k, at[k], seen[k], p, at_ms(ms), centre, v, params);
  }
};
}  // namespace

TEST(Gait, AFootSeenTwiceInPlaceStandsSinceTheFirstSighting) {
  // Body at 1 m/s along +x; foot 0 seen at x = 0.3 (ahead of the centre at
  // 0) at 0 ms, and 1 cm from there at 40 ms: it stands since 0 ms, at its
  // first sighting's place; predicted there at any later time.
  Legs l;
  const Velocity2 v{1.0, 0.0};
  l.see(0, {0.3, 0.1}, 0, {0.0, 0.0}, v);
  EXPECT_EQ(l.g.legs[0].landed_us, 0);
  l.see(0, {0.31, 0.1}, 40, {0.04, 0.0}, v);
  EXPECT_EQ(l.g.legs[0].landed_us, at_ms(0));
  EXPECT_EQ(l.at[0], (Point2{0.31, 0.1}));
  EXPECT_EQ(predicted_leg(l.g, 0, l.at[0], l.seen[0], v, at_ms(400), GaitParams{}), (Point2{0.31, 0.1}));
  // 4 cm from where it landed (> still_m 3 cm): it lifted off.
  l.see(0, {0.35, 0.1}, 80, {0.08, 0.0}, v);
  EXPECT_EQ(l.g.legs[0].landed_us, 0);
  EXPECT_EQ(l.g.legs[0].lifted_us, at_ms(80));
}

TEST(Gait, ASlowFootBehindTheBodyIsLiftingOffNotLanding) {
  // Foot 1 at x = -0.3, the body at 0 walking +x: seen twice in place, but
  // behind the body, so it is not a landing (a swing starts slowly).
  Legs l;
  const Velocity2 v{1.0, 0.0};
  l.see(1, {-0.3, -0.1}, 0, {0.0, 0.0}, v);
  l.see(1, {-0.29, -0.1}, 40, {0.04, 0.0}, v);
  EXPECT_EQ(l.g.legs[1].landed_us, 0);
  // A swinging foot is predicted on with the body: 0.4 s at 1 m/s from its last sighting.
  EXPECT_NEAR(predicted_leg(l.g, 1, l.at[1], l.seen[1], v, at_ms(440), GaitParams{}).x_m, -0.29 + 0.4, 1e-9);
  // Standing still (no gait below 0.4 m/s) a foot behind the centre stands.
  Legs s;
  s.see(1, {-0.1, -0.1}, 0, {0.0, 0.0}, {0.0, 0.0});
  s.see(1, {-0.1, -0.1}, 40, {0.0, 0.0}, {0.0, 0.0});
  EXPECT_EQ(s.g.legs[1].landed_us, at_ms(0));
}

TEST(Gait, AHiddenStandingFootLiftsOffWhenTheOtherLands) {
  // Foot 0 stands at x = 0.3 since 0 ms: predicted there. Foot 1 lands at
  // x = 1.0 (seen there at 400 and 440 ms: landed at 400 ms, after foot 0),
  // so foot 0 lifts off, from its last sighting at 440 ms: hidden since, at
  // 540 ms it is 2 (swing_speed_factor) x 1 m/s x 0.1 s = 0.2 m on.
  Legs l;
  const Velocity2 v{1.0, 0.0};
  l.see(0, {0.3, 0.1}, 0, {0.0, 0.0}, v);
  l.see(0, {0.3, 0.1}, 40, {0.04, 0.0}, v);
  EXPECT_EQ(predicted_leg(l.g, 0, l.at[0], l.seen[0], v, at_ms(540), GaitParams{}), (Point2{0.3, 0.1}));
  l.see(1, {1.0, -0.1}, 400, {0.4, 0.0}, v);
  l.see(1, {1.0, -0.1}, 440, {0.44, 0.0}, v);
  l.see(0, {0.3, 0.1}, 440, {0.44, 0.0}, v);   // still standing (behind now, but it landed long ago)
  EXPECT_EQ(l.g.legs[1].landed_us, at_ms(400));
  EXPECT_EQ(l.g.legs[0].landed_us, at_ms(0));
  const Point2 p = predicted_leg(l.g, 0, l.at[0], l.seen[0], v, at_ms(540), GaitParams{});
  EXPECT_NEAR(p.x_m, 0.5, 1e-9);
  EXPECT_NEAR(p.y_m, 0.1, 1e-12);
}

TEST(Gait, AFootSwingingFarAheadOfTheBodyIsLanding) {
  // Body at 1 m/s along +x. Foot 0 seen at x = 0.30 then 0.35 (5 cm on: not
  // standing) with the centre at 0.04: 0.31 m ahead, at least landing_ahead_m
  // (0.1 m), so it is landing. Hidden from then, it stays at 0.35 until foot 1
  // lands after it (seen at 1.0 at 400 and 440 ms: landed at 400 ms); then it
  // lifts off and swings on at 2 x 1 m/s: at 540 ms, 0.35 + 2 x 0.14 = 0.63.
  Legs l;
  const Velocity2 v{1.0, 0.0};
  l.see(0, {0.30, 0.1}, 0, {0.0, 0.0}, v);
  l.see(0, {0.35, 0.1}, 40, {0.04, 0.0}, v);
  EXPECT_EQ(l.g.legs[0].landed_us, 0);
  EXPECT_TRUE(l.g.legs[0].ahead);
  EXPECT_EQ(predicted_leg(l.g, 0, l.at[0], l.seen[0], v, at_ms(390), GaitParams{}), (Point2{0.35, 0.1}));
  l.see(1, {1.0, -0.1}, 400, {0.4, 0.0}, v);
  l.see(1, {1.0, -0.1}, 440, {0.44, 0.0}, v);
  EXPECT_EQ(l.g.legs[1].landed_us, at_ms(400));
  EXPECT_NEAR(predicted_leg(l.g, 0, l.at[0], l.seen[0], v, at_ms(540), GaitParams{}).x_m, 0.63, 1e-9);
  // A swinging foot 5 cm ahead (mid-swing, or a mannequin's leg and the
  // centre's noise) is not landing: it moves on with the body, 0.4 m in 0.4 s.
  Legs m;
  m.see(0, {0.00, 0.1}, 0, {0.0, 0.0}, v);
  m.see(0, {0.09, 0.1}, 40, {0.04, 0.0}, v);
  EXPECT_FALSE(m.g.legs[0].ahead);
  EXPECT_NEAR(predicted_leg(m.g, 0, m.at[0], m.seen[0], v, at_ms(440), GaitParams{}).x_m, 0.49, 1e-9);
}

TEST(Gait, AWalkerWalksAPushedMannequinDoesNot) {
  const GaitParams params;
  const Velocity2 v{1.0, 0.0};
  // Walker: foot 0 stands at x = 0.3 from 0 ms; at 120 ms it has stood
  // gait_still_s (0.12 s) while the body moved at 1 m/s: walking, for
  // gait_memory_s (0.5 s) after.
  Legs w;
  for (int ms = 0; ms <= 80; ms += 40) w.see(0, {0.3, 0.1}, ms, {0.001 * ms, 0.0}, v);
  EXPECT_FALSE(walking(w.g, at_ms(80), params));
  w.see(0, {0.3, 0.1}, 120, {0.12, 0.0}, v);
  EXPECT_TRUE(walking(w.g, at_ms(120), params));
  EXPECT_TRUE(walking(w.g, at_ms(620), params));
  EXPECT_FALSE(walking(w.g, at_ms(621), params));
  // Mannequin: legs beside the centre, moving with it 4 cm per 40 ms (more
  // than still_m): never standing, never walking.
  Legs m;
  for (int ms = 0; ms <= 2000; ms += 40)
    for (int k = 0; k < 2; ++k) m.see(k, {0.001 * ms, k ? -0.1 : 0.1}, ms, {0.001 * ms, 0.0}, v);
  EXPECT_EQ(m.g.walking_us, 0);
  EXPECT_EQ(m.g.legs[0].landed_us, 0);
}
