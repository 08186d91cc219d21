#include "render.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ssm::tools {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(0, 0, 0), kDark(60, 60, 60);

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

int px_len(const ViewParams& v, double m) { return std::max(1, static_cast<int>(std::lround(m * v.px_per_m))); }

void draw_grid(cv::Mat& img, const ViewParams& v) {
  for (double x = std::ceil(v.x_min_m * 2) / 2; x <= v.x_max_m + 1e-9; x += 0.5) {
    const bool metre = std::abs(x - std::round(x)) < 1e-9;
    cv::line(img, world_to_pixel(v, {x, v.y_min_m}), world_to_pixel(v, {x, v.y_max_m}),
             metre ? cv::Scalar(205, 205, 205) : colours::grid, 1);
    if (metre) cv::putText(img, fmt("%.0f", x), world_to_pixel(v, {x, v.y_min_m}) + cv::Point(3, -6), kFont, 0.4, kDark, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(v.y_min_m * 2) / 2; y <= v.y_max_m + 1e-9; y += 0.5) {
    const bool metre = std::abs(y - std::round(y)) < 1e-9;
    cv::line(img, world_to_pixel(v, {v.x_min_m, y}), world_to_pixel(v, {v.x_max_m, y}),
             metre ? cv::Scalar(205, 205, 205) : colours::grid, 1);
    if (metre) cv::putText(img, fmt("%.0f", y), world_to_pixel(v, {v.x_min_m, y}) + cv::Point(4, -4), kFont, 0.4, kDark, 1, cv::LINE_AA);
  }
  // Scale bar: 1 m, bottom left of the map.
  const cv::Point b0(30, image_size(v).height - 40), b1 = b0 + cv::Point(px_len(v, 1.0), 0);
  cv::line(img, b0, b1, kBlack, 3);
  cv::line(img, b0 + cv::Point(0, -6), b0 + cv::Point(0, 6), kBlack, 2);
  cv::line(img, b1 + cv::Point(0, -6), b1 + cv::Point(0, 6), kBlack, 2);
  cv::putText(img, "1 m", b0 + cv::Point(px_len(v, 1.0) / 2 - 14, -10), kFont, 0.45, kBlack, 1, cv::LINE_AA);
  cv::putText(img, "x [m]", world_to_pixel(v, {v.x_max_m, v.y_min_m}) + cv::Point(-50, -20), kFont, 0.45, kDark, 1, cv::LINE_AA);
  cv::putText(img, "y [m]", world_to_pixel(v, {v.x_min_m, v.y_max_m}) + cv::Point(25, 16), kFont, 0.45, kDark, 1, cv::LINE_AA);
}

std::vector<cv::Point> to_pixels(const ViewParams& v, const core::Polygon& poly) {
  std::vector<cv::Point> out;
  out.reserve(poly.size());
  for (const auto& p : poly) out.push_back(world_to_pixel(v, p));
  return out;
}

void draw_occlusions(cv::Mat& img, const ViewParams& v, const Scene& s) {
  if (s.occlusions.empty()) return;
  // Static first, dynamic over it; each kind blended once so overlaps do not darken.
  for (bool dynamic : {false, true}) {
    cv::Mat overlay = img.clone();
    bool any = false;
    for (const auto& o : s.occlusions) {
      if (o.dynamic != dynamic || o.polygon.size() < 3) continue;
      const std::vector<std::vector<cv::Point>> polys{to_pixels(v, o.polygon)};
      cv::fillPoly(overlay, polys, dynamic ? colours::dynamic_occlusion : colours::static_occlusion, cv::LINE_AA);
      any = true;
    }
    if (any) cv::addWeighted(overlay, colours::occlusion_alpha, img, 1.0 - colours::occlusion_alpha, 0.0, img);
  }
}

void dashed_circle(cv::Mat& img, cv::Point c, int r, const cv::Scalar& col, int thickness) {
  const int n = std::max(12, static_cast<int>(2 * M_PI * r / 10));
  for (int i = 0; i < n; i += 2)
    cv::ellipse(img, c, {r, r}, 0, 360.0 * i / n, 360.0 * (i + 1) / n, col, thickness, cv::LINE_AA);
}

void draw_panel(cv::Mat& img, const ViewParams& v, const Scene& s) {
  const int x0 = image_size(v).width - v.panel_width_px;
  cv::rectangle(img, {x0, 0}, {img.cols - 1, img.rows - 1}, cv::Scalar(245, 245, 245), cv::FILLED);
  cv::line(img, {x0, 0}, {x0, img.rows - 1}, kDark, 1);
  const cv::Point lc = lamp_centre(v);
  const cv::Scalar& lamp = s.lamp == Lamp::run    ? colours::lamp_run
                           : s.lamp == Lamp::slow ? colours::lamp_slow
                           : s.lamp == Lamp::stop ? colours::lamp_stop
                                                  : colours::lamp_unknown;
  cv::circle(img, lc, 34, lamp, cv::FILLED, cv::LINE_AA);
  cv::circle(img, lc, 34, kBlack, 2, cv::LINE_AA);
  const char* state = s.lamp == Lamp::run ? "RUN" : s.lamp == Lamp::slow ? "SLOW" : s.lamp == Lamp::stop ? "STOP" : "NO STATUS";
  cv::putText(img, state, {lc.x + 50, lc.y + 10}, kFont, 0.9, kBlack, 2, cv::LINE_AA);

  int y = lc.y + 70;
  auto line = [&](const std::string& text, double scale = 0.5) {
    cv::putText(img, text, {x0 + 14, y}, kFont, scale, kBlack, 1, cv::LINE_AA);
    y += static_cast<int>(26 * scale / 0.5);
  };
  line(fmt("t = %.2f s", s.t_s), 0.6);
  if (!s.mode.empty()) line("mode: " + s.mode);
  if (s.speed_limit_m_s) line(fmt("speed limit: %.2f m/s", *s.speed_limit_m_s));
  if (!s.reason.empty()) line("reason: " + s.reason.substr(0, 30));
  if (s.min_margin_m) line(fmt("min margin D-S: %.2f m", *s.min_margin_m));
  if (!s.decisive_label.empty()) line("decisive: " + s.decisive_label);
  if (s.decisive_distance_m) line(fmt("  D = %.2f m", *s.decisive_distance_m));
  if (s.decisive_separation_m) line(fmt("  S = %.2f m", *s.decisive_separation_m));
  line(fmt("tracked humans: %.0f", static_cast<double>(s.humans.size())));
  if (!s.tracker_status.empty()) line("tracker: " + s.tracker_status);
  if (s.truth_min_distance_m) line(fmt("truth TCP-human: %.2f m", *s.truth_min_distance_m));
  if (s.tcp_speed_m_s) line(fmt("truth TCP speed: %.2f m/s", *s.tcp_speed_m_s));
  y += 10;
  // Legend.
  auto key = [&](const cv::Scalar& c, const std::string& text, bool fill) {
    if (fill) cv::rectangle(img, {x0 + 14, y - 11}, {x0 + 36, y + 3}, c, cv::FILLED);
    else cv::circle(img, {x0 + 25, y - 4}, 7, c, 2, cv::LINE_AA);
    cv::putText(img, text, {x0 + 46, y}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
    y += 22;
  };
  for (std::size_t i = 0; i < s.scans.size(); ++i)
    key(scanner_colour(s.scans[i].colour_index), "scan " + s.scans[i].scanner_id, true);
  key(colours::human, "human (body; dashed +2 sigma)", false);
  key(colours::human_separation, "human + S (robot centre inside: stop)", false);
  key(colours::robot, "robot circle", false);
  key(colours::separation, "robot + S (human centre inside: stop)", false);
  key(colours::static_occlusion, "occluded (static)", true);
  key(colours::dynamic_occlusion, "occluded (dynamic)", true);
  key(colours::static_object, "background objects", true);
}

}  // namespace

const cv::Scalar& scanner_colour(int index) {
  static const cv::Scalar palette[] = {{255, 120, 0}, {0, 160, 0}, {200, 0, 200}, {0, 120, 255}, {120, 60, 0}};
  return palette[static_cast<std::size_t>(std::abs(index)) % std::size(palette)];
}

ViewParams fit_view(const Scene& scene, double px_per_m) {
  ViewParams v;
  v.px_per_m = px_per_m;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto grow = [&](core::Point2 p) { x0 = std::min(x0, p.x_m), x1 = std::max(x1, p.x_m), y0 = std::min(y0, p.y_m), y1 = std::max(y1, p.y_m); };
  for (const auto& p : scene.protected_area) grow(p);
  for (const auto& p : scene.scanner_poses) grow({p.x_m, p.y_m});
  if (std::isfinite(x0)) {
    v.x_min_m = x0 - 0.5, v.x_max_m = x1 + 0.5, v.y_min_m = y0 - 0.5, v.y_max_m = y1 + 0.5;
  }
  return v;
}

cv::Size image_size(const ViewParams& v) {
  return {static_cast<int>(std::lround((v.x_max_m - v.x_min_m) * v.px_per_m)) + v.panel_width_px,
          static_cast<int>(std::lround((v.y_max_m - v.y_min_m) * v.px_per_m))};
}

cv::Point world_to_pixel(const ViewParams& v, core::Point2 p) {
  return {static_cast<int>(std::lround((p.x_m - v.x_min_m) * v.px_per_m)),
          static_cast<int>(std::lround((v.y_max_m - p.y_m) * v.px_per_m))};
}

cv::Point lamp_centre(const ViewParams& v) {
  return {image_size(v).width - v.panel_width_px + 54, 54};
}

cv::Mat render_scene(const Scene& s, const ViewParams& v) {
  cv::Mat img(image_size(v), CV_8UC3, colours::background);
  draw_grid(img, v);
  draw_occlusions(img, v, s);
  if (s.protected_area.size() >= 3) {
    const std::vector<std::vector<cv::Point>> pa{to_pixels(v, s.protected_area)};
    cv::polylines(img, pa, true, cv::Scalar(160, 160, 160), 1, cv::LINE_AA);
  }
  for (const auto& c : s.static_circles)
    cv::circle(img, world_to_pixel(v, c.centre), px_len(v, c.radius_m), colours::static_object, cv::FILLED, cv::LINE_AA);
  for (const auto& g : s.static_segments)
    cv::line(img, world_to_pixel(v, g.a), world_to_pixel(v, g.b), colours::static_object, 3, cv::LINE_AA);
  for (const auto& p : s.scanner_poses) {
    const cv::Point c = world_to_pixel(v, {p.x_m, p.y_m});
    const cv::Point d = world_to_pixel(v, {p.x_m + 0.3 * std::cos(p.yaw_rad), p.y_m + 0.3 * std::sin(p.yaw_rad)});
    cv::rectangle(img, c - cv::Point(6, 6), c + cv::Point(6, 6), kBlack, 2);
    cv::arrowedLine(img, c, d, kBlack, 1, cv::LINE_AA, 0, 0.3);
  }
  for (const auto& sc : s.scans)
    for (const auto& p : sc.points) cv::circle(img, world_to_pixel(v, p), 2, scanner_colour(sc.colour_index), cv::FILLED);

  for (const auto& r : s.robot) {
    const cv::Point c = world_to_pixel(v, r.centre);
    if (r.separation_m) dashed_circle(img, c, px_len(v, *r.separation_m), colours::separation, 2);
    cv::circle(img, c, px_len(v, r.radius_m), colours::robot, 2, cv::LINE_AA);
    cv::putText(img, r.name, c + cv::Point(px_len(v, r.radius_m) + 3, 4), kFont, 0.4, colours::robot, 1, cv::LINE_AA);
  }
  if (s.truth_tcp) {
    const cv::Point c = world_to_pixel(v, *s.truth_tcp);
    cv::drawMarker(img, c, cv::Scalar(0, 100, 0), cv::MARKER_CROSS, 14, 2);
  }
  for (const auto& h : s.humans) {
    const cv::Point c = world_to_pixel(v, h.centre);
    cv::circle(img, c, px_len(v, h.radius_m), colours::human, 2, cv::LINE_AA);
    if (h.uncertainty_radius_m > h.radius_m) dashed_circle(img, c, px_len(v, h.uncertainty_radius_m), colours::human, 1);
    if (h.separation_m) cv::circle(img, c, px_len(v, *h.separation_m), colours::human_separation, 2, cv::LINE_AA);
    const cv::Point tip = world_to_pixel(v, {h.centre.x_m + h.velocity.vx_m_s, h.centre.y_m + h.velocity.vy_m_s});
    if (tip != c) cv::arrowedLine(img, c, tip, colours::human, 2, cv::LINE_AA, 0, 0.2);
    cv::putText(img, std::to_string(h.id) + (h.coasting ? "?" : ""), c + cv::Point(px_len(v, h.radius_m) + 3, -4),
                kFont, 0.5, colours::human, 1, cv::LINE_AA);
  }
  for (const auto& t : s.truth_humans)
    cv::drawMarker(img, world_to_pixel(v, t.centre), cv::Scalar(0, 100, 0), cv::MARKER_TILTED_CROSS, 12, 2);
  draw_panel(img, v, s);
  return img;
}

}  // namespace ssm::tools
