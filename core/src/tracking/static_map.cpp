#include "ssm/core/tracking/static_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssm::core::inline tracking {

std::vector<ParamProblem> static_map_problems(const StaticMapParams& p) {
  std::vector<ParamProblem> out;
  const auto positive = [&](const char* key, double v) {
    if (!(v > 0.0)) out.push_back({key, "must be > 0"});
  };
  const auto non_negative = [&](const char* key, double v) {
    if (!(v >= 0.0)) out.push_back({key, "must be >= 0"});
  };
  positive("cell_size_m", p.cell_size_m);
  positive("extent_m", p.extent_m);
  positive("hit_log_odds", p.hit_log_odds);
  non_negative("free_log_odds", p.free_log_odds);
  positive("occupied_log_odds", p.occupied_log_odds);
  positive("max_log_odds", p.max_log_odds);
  if (!(p.min_log_odds <= 0.0)) out.push_back({"min_log_odds", "must be <= 0"});
  non_negative("decay_per_s", p.decay_per_s);
  non_negative("free_margin_m", p.free_margin_m);
  positive("max_free_range_m", p.max_free_range_m);
  non_negative("track_clearance_m", p.track_clearance_m);
  positive("person_travel_m", p.person_travel_m);
  non_negative("min_static_s", p.min_static_s);
  if (p.extent_m < 2.0 * (p.max_free_range_m + p.free_margin_m))
    out.push_back({"extent_m", "must be at least 2 x (max_free_range_m + free_margin_m): a scan fits in the window"});
  non_negative("query_radius_m", p.query_radius_m);
  if (p.cell_size_m > 0.0 && p.query_radius_m > 4.0 * p.cell_size_m)
    out.push_back({"query_radius_m", "at most 4 cells (4 x cell_size_m)"});
  if (!(p.birth_max_log_odds < p.occupied_log_odds))
    out.push_back({"birth_max_log_odds", "must be < occupied_log_odds"});
  if (p.occupied_log_odds > p.max_log_odds) out.push_back({"occupied_log_odds", "must be <= max_log_odds"});
  if (p.cell_size_m > 0.0 && p.extent_m / p.cell_size_m > 8192.0)
    out.push_back({"extent_m", "at most 8192 cells per side (extent_m / cell_size_m)"});
  if (p.cell_size_m > 0.0 && p.extent_m < 4.0 * p.cell_size_m)
    out.push_back({"extent_m", "must be at least 4 cells (4 x cell_size_m)"});
  return out;
}

StaticMap::StaticMap(const StaticMapParams& params) : params_(params) {
  n_ = std::max(4, static_cast<int>(std::ceil(params_.extent_m / params_.cell_size_m)));
  slots_.resize(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_));
}

std::int32_t StaticMap::index(double v_m) const {
  return static_cast<std::int32_t>(std::floor(v_m / params_.cell_size_m));
}

StaticMap::Slot& StaticMap::slot(std::int32_t kx, std::int32_t ky) {
  const int ix = ((kx % n_) + n_) % n_, iy = ((ky % n_) + n_) % n_;
  return slots_[static_cast<std::size_t>(ix) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(iy)];
}

const StaticMap::Slot* StaticMap::find(std::int32_t kx, std::int32_t ky) const {
  const Slot& s = const_cast<StaticMap*>(this)->slot(kx, ky);
  return s.kx == kx && s.ky == ky ? &s : nullptr;
}

float StaticMap::decayed(const Slot& s, TimeUs t_us) const {
  const double dt_s = t_us > s.t_us ? us_to_s(t_us - s.t_us) : 0.0;
  const double loss = params_.decay_per_s * dt_s;
  const double mag = std::max(0.0, std::abs(static_cast<double>(s.l)) - loss);
  return static_cast<float>(s.l < 0.0f ? -mag : mag);
}

void StaticMap::add(std::int32_t kx, std::int32_t ky, double delta, TimeUs t_us) {
  Slot& s = slot(kx, ky);
  if (s.kx != kx || s.ky != ky) s = Slot{0.0f, kx, ky, t_us, t_us, 0};   // a cell the window had forgotten
  const float before = decayed(s, t_us);
  const double l = static_cast<double>(before) + delta;
  s.l = static_cast<float>(std::clamp(l, params_.min_log_odds, params_.max_log_odds));
  if (!(before > 0.0f) && s.l > 0.0f) s.positive_since_us = t_us;
  s.t_us = std::max(s.t_us, t_us);
}

void StaticMap::add_hit(Point2 p, TimeUs t_us) {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return;
  add(index(p.x_m), index(p.y_m), params_.hit_log_odds, t_us);
}

template <class F>
void StaticMap::trace(Point2 origin, Point2 end, F&& f) const {
  const Point2 d = end - origin;
  const double len = norm(d);
  const double free_len = std::min(len - params_.free_margin_m, params_.max_free_range_m);
  if (!(free_len > 0.0)) return;
  // Amanatides-Woo: every cell the segment origin -> origin + free_len * u crosses, once.
  const double ux = d.x_m / len, uy = d.y_m / len, c = params_.cell_size_m;
  std::int32_t kx = index(origin.x_m), ky = index(origin.y_m);
  const std::int32_t ex = index(origin.x_m + free_len * ux), ey = index(origin.y_m + free_len * uy);
  const int sx = ux > 0 ? 1 : -1, sy = uy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = ux != 0.0 ? c / std::abs(ux) : inf, dty = uy != 0.0 ? c / std::abs(uy) : inf;
  double tx = ux != 0.0 ? ((kx + (sx > 0 ? 1 : 0)) * c - origin.x_m) / ux : inf;
  double ty = uy != 0.0 ? ((ky + (sy > 0 ? 1 : 0)) * c - origin.y_m) / uy : inf;
  const int max_steps = static_cast<int>(2.0 * free_len / c) + 4;   // a bound against rounding
  for (int step = 0; step < max_steps; ++step) {
    f(kx, ky);
    if (kx == ex && ky == ey) break;
    if (tx < ty) {
      kx += sx;
      tx += dtx;
    } else {
      ky += sy;
      ty += dty;
    }
  }
}

namespace {
bool finite(Point2 p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m); }
}  // namespace

void StaticMap::add_ray(Point2 origin, Point2 end, bool hit, TimeUs t_us) {
  if (!finite(origin) || !finite(end)) return;
  if (params_.free_log_odds > 0.0)
    trace(origin, end, [&](std::int32_t kx, std::int32_t ky) { add(kx, ky, -params_.free_log_odds, t_us); });
  if (hit) add(index(end.x_m), index(end.y_m), params_.hit_log_odds, t_us);
}

void StaticMap::add_scan(Point2 origin, const std::vector<MapBeam>& beams, TimeUs t_us) {
  if (!finite(origin)) return;
  ++scan_;
  if (scan_ == 0) {   // wrapped: no slot may look counted by this scan
    for (Slot& s : slots_) s.scan = 0;
    scan_ = 1;
  }
  const auto once = [&](std::int32_t kx, std::int32_t ky, double delta) {
    Slot& s = slot(kx, ky);
    if (s.kx == kx && s.ky == ky && s.scan == scan_) return;
    add(kx, ky, delta, t_us);
    slot(kx, ky).scan = scan_;
  };
  for (const MapBeam& b : beams)
    if (b.hit && finite(b.end)) once(index(b.end.x_m), index(b.end.y_m), params_.hit_log_odds);
  if (params_.free_log_odds > 0.0)
    for (const MapBeam& b : beams)
      if (finite(b.end))
        trace(origin, b.end, [&](std::int32_t kx, std::int32_t ky) { once(kx, ky, -params_.free_log_odds); });
}

bool StaticMap::static_slot(const Slot& s, TimeUs t_us) const {
  return decayed(s, t_us) >= params_.occupied_log_odds && t_us - s.positive_since_us >= s_to_us(params_.min_static_s);
}

bool StaticMap::occupied(Point2 p, TimeUs t_us) const {
  if (!finite(p)) return false;
  const Slot* s = find(index(p.x_m), index(p.y_m));
  return s && static_slot(*s, t_us);
}

double StaticMap::log_odds(Point2 p, TimeUs t_us) const {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return 0.0;
  const Slot* s = find(index(p.x_m), index(p.y_m));
  return s ? static_cast<double>(decayed(*s, t_us)) : 0.0;
}

}  // namespace ssm::core::tracking

namespace ssm::core::inline tracking {

bool StaticMap::occupied_near(Point2 p, TimeUs t_us, double radius_m) const {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(radius_m)) return false;
  const double r = std::clamp(radius_m, 0.0, 4.0 * params_.cell_size_m);   // a bounded look-up
  const std::int32_t x0 = index(p.x_m - r), x1 = index(p.x_m + r), y0 = index(p.y_m - r), y1 = index(p.y_m + r);
  for (std::int32_t kx = x0; kx <= x1; ++kx)
    for (std::int32_t ky = y0; ky <= y1; ++ky)
      if (const Slot* s = find(kx, ky); s && static_slot(*s, t_us)) return true;
  return false;
}

}  // namespace ssm::core::tracking
