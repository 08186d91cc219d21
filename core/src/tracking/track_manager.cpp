#include "ssm/core/tracking/track_manager.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <tuple>

#include "ssm/core/base/hungarian.hpp"

namespace ssm::core::inline tracking {

namespace {

constexpr double kForbidden = 1e30;

double distance_sq(Point2 a, Point2 b) {
  const Point2 d = a - b;
  return d.x_m * d.x_m + d.y_m * d.y_m;
}

// Where leg k of a track is now: a standing foot stays where it stands until
// the other one lands, a swinging one moves on (gait.hpp).
Point2 predicted_leg(const Track& t, int k, TimeUs stamp_us, const GaitParams& g) {
  return tracking::predicted_leg(t.gait, k, t.legs[k], t.leg_seen_us[k], t.kf.velocity(), stamp_us, g);
}

// Pairs among legs[idx] minimising the sum of pair distances (each at most
// max_sep_m) plus max_sep_m / 2 per leg left alone. Exact over subsets for
// groups of up to 12 legs within reach of each other; a larger group (a
// crowd) is paired closest first.
std::vector<std::pair<int, int>> pair_legs(const std::vector<Leg>& legs, const std::vector<int>& idx,
                                           double max_sep_m) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(idx.size());
  // Groups: legs connected by pairs within max_sep_m.
  std::vector<int> group(n, -1);
  int groups = 0;
  for (int s = 0; s < n; ++s) {
    if (group[s] >= 0) continue;
    std::vector<int> stack{s};
    group[s] = groups;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int b = 0; b < n; ++b)
        if (group[b] < 0 && distance(legs[idx[a]].centre, legs[idx[b]].centre) <= max_sep_m) {
          group[b] = groups;
          stack.push_back(b);
        }
    }
    ++groups;
  }
  const double lone = 0.5 * max_sep_m;
  for (int g = 0; g < groups; ++g) {
    std::vector<int> m;
    for (int a = 0; a < n; ++a)
      if (group[a] == g) m.push_back(idx[a]);
    const int k = static_cast<int>(m.size());
    if (k < 2) continue;
    const auto d = [&](int a, int b) { return distance(legs[m[a]].centre, legs[m[b]].centre); };
    if (k > 12) {
      std::vector<std::tuple<double, int, int>> pairs;
      for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b)
          if (d(a, b) <= max_sep_m) pairs.emplace_back(d(a, b), a, b);
      std::sort(pairs.begin(), pairs.end());
      std::vector<bool> u(k, false);
      for (const auto& [dist, a, b] : pairs)
        if (!u[a] && !u[b]) {
          u[a] = u[b] = true;
          out.emplace_back(m[a], m[b]);
        }
      continue;
    }
    // best[mask]: least cost of settling the legs in mask; the lowest leg of a
    // mask is either alone or paired with another leg of the mask.
    const int full = (1 << k) - 1;
    std::vector<double> best(static_cast<std::size_t>(full) + 1, 0.0);
    std::vector<int> choice(static_cast<std::size_t>(full) + 1, -1);
    for (int mask = 1; mask <= full; ++mask) {
      const int a = std::countr_zero(static_cast<unsigned>(mask));
      const int rest = mask & ~(1 << a);
      best[mask] = lone + best[rest];
      choice[mask] = -1;
      for (int b = a + 1; b < k; ++b) {
        if (!(rest & (1 << b)) || d(a, b) > max_sep_m) continue;
        const double c = d(a, b) + best[rest & ~(1 << b)];
        if (c < best[mask]) {
          best[mask] = c;
          choice[mask] = b;
        }
      }
    }
    for (int mask = full; mask;) {
      const int a = std::countr_zero(static_cast<unsigned>(mask));
      const int b = choice[mask];
      if (b >= 0) {
        out.emplace_back(m[a], m[b]);
        mask &= ~((1 << a) | (1 << b));
      } else {
        mask &= ~(1 << a);
      }
    }
  }
  return out;
}

}  // namespace

bool TrackManager::update(const std::vector<Leg>& legs, TimeUs stamp_us, const VisibilityTest& visible) {
  if (started_ && stamp_us < last_stamp_us_) return false;
  const double dt = started_ ? us_to_s(stamp_us - last_stamp_us_) : 0.0;
  started_ = true;
  last_stamp_us_ = stamp_us;
  const TrackParams& p = params_;
  for (auto& t : tracks_) t.kf.predict(dt, p.kalman);

  // Legs (rows) to track slots (columns, two per track): the leg's squared
  // distance to the predicted centre over the leg spread plus the track's
  // position variance. A track whose position is uncertain reaches farther.
  const int rows = static_cast<int>(legs.size()), cols = 2 * static_cast<int>(tracks_.size());
  cost_.assign(static_cast<std::size_t>(rows) * cols, kForbidden);
  const double spread2 = p.leg_spread_m * p.leg_spread_m;
  // A slot whose leg was seen within leg_memory_s costs by the distance to
  // where that leg should be now (a few cm at 25 Hz, while the legs of two
  // people side by side are 0.2 m apart or more), over leg_spread_m / 2.
  const double leg2 = 0.25 * spread2;
  for (int c = 0; c < cols / 2; ++c) {
    const Track& t = tracks_[c];
    const double var = t.kf.position_var_m2();
    const double gate = std::min(p.gate_distance_m, p.leg_gate_m + p.gate_sigmas * std::sqrt(var));
    for (int k = 0; k < 2; ++k) {
      const bool known = t.leg_seen_us[k] != 0 && us_to_s(stamp_us - t.leg_seen_us[k]) <= p.leg_memory_s;
      const Point2 leg_now = known ? predicted_leg(t, k, stamp_us, p.gait) : Point2{};
      for (int r = 0; r < rows; ++r) {
        const double d = distance(legs[r].centre, t.kf.position());
        if (d > gate) continue;
        double cost = d * d / (spread2 + var);
        if (known) cost = std::min(cost, distance_sq(legs[r].centre, leg_now) / (leg2 + var));
        // The second slot a little dearer, so a lone leg between two tracks
        // goes to the one without a leg yet only when that is as near.
        cost_[static_cast<std::size_t>(r) * cols + 2 * c + k] = cost + (k == 1 ? 1e-3 : 0.0);
      }
    }
  }
  const Assignment a = solve_assignment(cost_, rows, cols, 0.5 * kForbidden);

  std::vector<std::array<const Leg*, 2>> got(tracks_.size(), {nullptr, nullptr});
  std::vector<bool> taken(legs.size(), false);
  for (int r = 0; r < rows; ++r) {
    const int c = a.row_to_col[r];
    if (c < 0) continue;
    taken[r] = true;
    got[c / 2][c % 2] = &legs[r];
  }
  for (auto& g : got)
    if (!g[0]) std::swap(g[0], g[1]);
  // The second leg, gated by the first: a swinging foot can be a step ahead
  // of the body, beyond the centre's gate (a walker starting off from
  // standing, a runner), but never farther from the other foot than a step
  // (step_reach_m).
  // Only legs nobody took, nearest to the first leg first.
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (!got[i][0] || got[i][1] || got[i][0]->width_m >= params_.both_legs_width_m) continue;
    int best = -1;
    double best_d = params_.step_reach_m;
    for (int r = 0; r < rows; ++r) {
      if (taken[r] || legs[r].width_m >= params_.both_legs_width_m) continue;
      const double d = distance(legs[r].centre, got[i][0]->centre);
      if (d <= best_d) {
        best = r;
        best_d = d;
      }
    }
    if (best >= 0) {
      taken[best] = true;
      got[i][1] = &legs[best];
    }
  }
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (got[i][0]) measure(tracks_[i], got[i][0], got[i][1], stamp_us);
    else miss(tracks_[i], stamp_us, visible);
  }

  // Deletions. A tentative track near an established one is the latter's leg
  // taken for a person (the next frame gives it back to its owner).
  std::vector<bool> gone(tracks_.size(), false);
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Track& t = tracks_[i];
    const double unseen_s = us_to_s(stamp_us - t.updated_us);
    if (t.state != TrackState::tentative) {
      gone[i] = t.missed_s > p.coast_timeout_s || unseen_s > p.hidden_timeout_s;
      // Missed for coast_after_s where a scan could see it, next to a track
      // that has both legs now: the same person's second track.
      if (t.updated_us != stamp_us && t.missed_s > p.coast_after_s)
        for (std::size_t j = 0; j < tracks_.size(); ++j)
          gone[i] = gone[i] || (got[j][1] && distance(tracks_[j].kf.position(), t.kf.position()) < p.birth_exclusion_m);
      continue;
    }
    gone[i] = t.missed_s > p.tentative_timeout_s || unseen_s > 2.0 * p.tentative_timeout_s;
    for (const Track& o : tracks_)
      gone[i] = gone[i] || (o.state != TrackState::tentative &&
                            distance(o.kf.position(), t.kf.position()) < p.birth_exclusion_m);
  }
  std::size_t w = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (!gone[i]) tracks_[w++] = std::move(tracks_[i]);
  tracks_.resize(w);
  births(legs, taken, stamp_us);
  return true;
}

int TrackManager::end_tracks(const std::function<bool(const Track&)>& ended) {
  return static_cast<int>(std::erase_if(tracks_, ended));
}

void TrackManager::measure(Track& t, const Leg* a, const Leg* b, TimeUs stamp_us) {
  const TrackParams& p = params_;
  Point2 z;
  double var = p.kalman.meas_var_m2;
  double separation_m = 0.0;
  int legs_seen = 2;
  if (b) {
    // Both legs: the centre is their mean whatever the gait's phase (the
    // stance foot behind the body and the swinging one ahead, or the reverse).
    z = 0.5 * (a->centre + b->centre);
    separation_m = distance(a->centre, b->centre);
    // Keep each leg in the slot of the remembered leg it is nearer.
    const bool swap = distance(a->centre, predicted_leg(t, 1, stamp_us, p.gait)) +
                          distance(b->centre, predicted_leg(t, 0, stamp_us, p.gait)) <
                      distance(a->centre, predicted_leg(t, 0, stamp_us, p.gait)) +
                          distance(b->centre, predicted_leg(t, 1, stamp_us, p.gait));
    observe(t, swap ? 1 : 0, a->centre, stamp_us);
    observe(t, swap ? 0 : 1, b->centre, stamp_us);
  } else if (a->width_m >= p.both_legs_width_m) {
    // One cluster as wide as two legs together: both of them.
    z = a->centre;
    separation_m = std::max(0.0, a->width_m - 2.0 * leg_params_.leg_radius_m);
    observe(t, 0, a->centre, stamp_us);
    observe(t, 1, a->centre, stamp_us);
  } else {
    // One leg: the other hidden (behind it from this scanner, or in the
    // clutter). Which of the remembered legs is it?
    const auto remembered = [&](int k) {
      return t.leg_seen_us[k] != 0 && us_to_s(stamp_us - t.leg_seen_us[k]) <= p.leg_memory_s;
    };
    int k = 0;
    if (remembered(0) && remembered(1)) {
      k = distance(a->centre, predicted_leg(t, 0, stamp_us, p.gait)) <=
                  distance(a->centre, predicted_leg(t, 1, stamp_us, p.gait))
              ? 0
              : 1;
    } else if (remembered(0) || remembered(1)) {
      // Only leg m remembered: this is m again when it is where m should be,
      // else it is the other one.
      const int m = remembered(0) ? 0 : 1;
      k = distance(a->centre, predicted_leg(t, m, stamp_us, p.gait)) < 0.5 * p.leg_spread_m ? m : 1 - m;
    }
    const int o = 1 - k;
    legs_seen = 1;
    if (remembered(o)) {
      const Point2 other = predicted_leg(t, o, stamp_us, p.gait);
      z = 0.5 * (a->centre + other);
      separation_m = distance(a->centre, other);
      var = p.one_leg_meas_var_m2;
    } else {
      z = a->centre;
      separation_m = a->width_m;
      var = p.lone_leg_meas_var_m2;
    }
    observe(t, k, a->centre, stamp_us);
  }
  // A walker's feet: their mean swings about the body within each step.
  if (walking(t.gait, stamp_us, p.gait)) var = std::max(var, p.gait.meas_var_m2);
  t.kf.update(z, var);
  const double radius =
      std::max(leg_params_.min_radius_m, 0.5 * separation_m + leg_params_.leg_radius_m);
  t.radius_m = (1.0 - p.radius_smoothing) * t.radius_m + p.radius_smoothing * radius;
  t.leg_count = legs_seen;
  t.updated_us = t.checked_us = stamp_us;
  t.missed_s = 0.0;
  ++t.hits;
  if (t.state == TrackState::coasting) t.state = TrackState::confirmed;
  if (t.state == TrackState::tentative && t.hits >= p.confirm_hits &&
      us_to_s(stamp_us - t.born_us) >= p.confirm_s - 1e-9)
    t.state = TrackState::confirmed;
}

void TrackManager::observe(Track& t, int k, Point2 at, TimeUs stamp_us) const {
  observe_leg(t.gait, k, t.legs[k], t.leg_seen_us[k], at, stamp_us, t.kf.position(), t.kf.velocity(), params_.gait);
}

void TrackManager::miss(Track& t, TimeUs stamp_us, const VisibilityTest& visible) const {
  const Sight sight = visible ? visible(t.kf.position()) : Sight::in_view;
  // Missed time: the time since the last frame that looked for it, unless no
  // scan could see it now (time spent hidden is not a miss).
  if (sight != Sight::hidden) t.missed_s += us_to_s(stamp_us - t.checked_us);
  t.checked_us = stamp_us;
  if (sight == Sight::in_view || us_to_s(stamp_us - t.updated_us) > params_.coast_after_s) {
    t.leg_count = 0;
    if (t.state == TrackState::confirmed) t.state = TrackState::coasting;
  }
}

void TrackManager::birth(Point2 centre, double var_m2, double radius_m, int leg_count, Point2 leg_a,
                         Point2 leg_b, bool both_known, TimeUs stamp_us) {
  Track t;
  t.id = next_id_++;
  t.kf = KalmanCv(centre, var_m2, params_.kalman);
  t.radius_m = radius_m;
  t.leg_count = leg_count;
  t.born_us = t.updated_us = t.checked_us = stamp_us;
  t.hits = 1;
  t.legs = {leg_a, leg_b};
  t.leg_seen_us = {stamp_us, both_known ? stamp_us : TimeUs{0}};
  if (params_.confirm_hits <= 1 && params_.confirm_s <= 0.0) t.state = TrackState::confirmed;
  tracks_.push_back(t);
}

void TrackManager::births(const std::vector<Leg>& legs, const std::vector<bool>& taken, TimeUs stamp_us) {
  const TrackParams& p = params_;
  const LegParams& lp = leg_params_;
  const auto far_from_tracks = [&](Point2 c, double min_m) {
    return std::none_of(tracks_.begin(), tracks_.end(),
                        [&](const Track& t) { return distance(t.kf.position(), c) < min_m; });
  };
  // Free legs paired to minimise the total leg distance, a leg left alone
  // costing half of max_leg_separation_m (closest-first pairing would pair
  // the inner feet of two people standing side by side, 0.2 m apart, and
  // leave their outer ones alone). Pairs before lone legs, so a lone leg is
  // never born beside the pair it would have joined.
  std::vector<int> free;
  for (int i = 0; i < static_cast<int>(legs.size()); ++i)
    if (!taken[i]) free.push_back(i);
  std::vector<bool> used = taken;
  for (const auto& [i, j] : pair_legs(legs, free, lp.max_leg_separation_m)) {
    used[i] = used[j] = true;
    const double d = distance(legs[i].centre, legs[j].centre);
    const Point2 c = 0.5 * (legs[i].centre + legs[j].centre);
    if (!far_from_tracks(c, p.birth_exclusion_m)) continue;
    birth(c, p.kalman.meas_var_m2, std::max(lp.min_radius_m, 0.5 * d + lp.leg_radius_m), 2, legs[i].centre,
          legs[j].centre, true, stamp_us);
  }
  for (int i = 0; i < static_cast<int>(legs.size()); ++i) {
    if (used[i]) continue;
    const Leg& l = legs[i];
    const bool both = l.width_m >= p.both_legs_width_m;
    if (!far_from_tracks(l.centre, both ? p.birth_exclusion_m : p.lone_birth_exclusion_m)) continue;
    birth(l.centre, both ? p.kalman.meas_var_m2 : p.lone_leg_meas_var_m2,
          std::max(lp.min_radius_m, 0.5 * l.width_m + lp.leg_radius_m), both ? 2 : 1, l.centre, l.centre, both,
          stamp_us);
  }
}

}  // namespace ssm::core::tracking
