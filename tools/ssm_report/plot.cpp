#include "plot.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace ssm::tools {
namespace {

const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string fmt(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 6), v);
  return buf;
}

void dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c, int thickness) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(len / 8.0));
  for (int i = 0; i < n; i += 2) {
    const double t0 = static_cast<double>(i) / n, t1 = std::min(1.0, static_cast<double>(i + 1) / n);
    cv::line(img, a + (b - a) * t0, a + (b - a) * t1, c, thickness, cv::LINE_AA);
  }
}

struct Frame {  // data to pixel mapping of one panel
  cv::Rect r;
  double x0, x1, y0, y1;
  cv::Point px(double x, double y) const {
    const double u = (x - x0) / (x1 - x0), v = (y - y0) / (y1 - y0);
    return {r.x + static_cast<int>(std::lround(u * r.width)),
            r.y + r.height - static_cast<int>(std::lround(v * r.height))};
  }
};

void draw_series(cv::Mat& img, const Frame& f, const PlotSeries& s) {
  std::vector<cv::Point> run;
  double along_px = 0.0;  // path length so far: dashes follow the path, not each tiny segment
  auto flush = [&] {
    for (std::size_t i = 1; i < run.size(); ++i) {
      const double len = std::hypot(run[i].x - run[i - 1].x, run[i].y - run[i - 1].y);
      const bool on = !s.dashed || static_cast<long>((along_px + 0.5 * len) / 10.0) % 2 == 0;
      along_px += len;
      if (!on) continue;
      if (s.dashed && len > 20.0) dashed_line(img, run[i - 1], run[i], s.colour, s.thickness);
      else cv::line(img, run[i - 1], run[i], s.colour, s.thickness, cv::LINE_AA);
    }
    run.clear();
  };
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const cv::Point2d& p = s.points[i];
    if (!std::isfinite(p.y)) { flush(); continue; }
    if (s.step && !run.empty()) run.push_back(f.px(p.x, s.points[i - 1].y));
    run.push_back(f.px(p.x, p.y));
  }
  flush();
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) { step = m * mag; break; }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

cv::Mat render_plot(const PlotSpec& spec) {
  cv::Mat img(spec.size, CV_8UC3, kWhite);
  const int left = 110, right = 250, top = 60, bottom = 70, gap = 50;
  const int n = std::max<int>(1, static_cast<int>(spec.panels.size()));
  const int ph = (spec.size.height - top - bottom - gap * (n - 1)) / n;
  const int pw = spec.size.width - left - right;
  const double x0 = spec.x_min, x1 = spec.x_max > spec.x_min ? spec.x_max : spec.x_min + 1.0;

  int base = 0;
  const cv::Size ts = cv::getTextSize(spec.title, kFont, 0.9, 2, &base);
  cv::putText(img, spec.title, {(spec.size.width - ts.width) / 2, 38}, kFont, 0.9, kBlack, 2, cv::LINE_AA);
  const std::vector<double> xt = nice_ticks(x0, x1, 10);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;

  for (int k = 0; k < static_cast<int>(spec.panels.size()); ++k) {
    const PlotPanel& p = spec.panels[static_cast<std::size_t>(k)];
    double y0 = INFINITY, y1 = -INFINITY;
    for (const auto& s : p.series)
      for (const auto& pt : s.points)
        if (std::isfinite(pt.y) && pt.x >= x0 && pt.x <= x1) y0 = std::min(y0, pt.y), y1 = std::max(y1, pt.y);
    if (!std::isfinite(y0)) y0 = 0.0, y1 = 1.0;
    if (p.y_min) y0 = *p.y_min;
    if (p.y_max) y1 = *p.y_max;
    if (!(y1 > y0)) y1 = y0 + 1.0;
    const double pad = 0.05 * (y1 - y0);
    if (!p.y_max) y1 += pad;
    if (!p.y_min) y0 -= pad;

    Frame f{{left, top + k * (ph + gap), pw, ph}, x0, x1, y0, y1};
    for (const auto& sp : p.spans) {
      cv::Point a = f.px(std::max(sp.x0, x0), y1), b = f.px(std::min(sp.x1, x1), y0);
      if (b.x > a.x) cv::rectangle(img, a, b, sp.colour, cv::FILLED);
    }
    const std::vector<double> yt = nice_ticks(y0, y1, 6);
    const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
    for (double t : xt) {
      cv::line(img, f.px(t, y0), f.px(t, y1), kGrid, 1);
      cv::line(img, f.px(t, y0), f.px(t, y0) + cv::Point(0, 6), kBlack, 1);
      const std::string s = fmt(t, xstep);
      const cv::Size sz = cv::getTextSize(s, kFont, 0.5, 1, &base);
      cv::putText(img, s, f.px(t, y0) + cv::Point(-sz.width / 2, 24), kFont, 0.5, kBlack, 1, cv::LINE_AA);
    }
    for (double t : yt) {
      cv::line(img, f.px(x0, t), f.px(x1, t), kGrid, 1);
      cv::line(img, f.px(x0, t), f.px(x0, t) - cv::Point(6, 0), kBlack, 1);
      const std::string s = fmt(t, ystep);
      const cv::Size sz = cv::getTextSize(s, kFont, 0.5, 1, &base);
      cv::putText(img, s, f.px(x0, t) + cv::Point(-sz.width - 10, 5), kFont, 0.5, kBlack, 1, cv::LINE_AA);
    }
    for (const auto& m : p.markers)
      if (m.x >= x0 && m.x <= x1) dashed_line(img, f.px(m.x, y0), f.px(m.x, y1), m.colour, 1);
    // Series are drawn on a copy and only the panel's rectangle is kept: clipping.
    cv::Mat layer = img.clone();
    for (const auto& s : p.series) draw_series(layer, f, s);
    layer(f.r).copyTo(img(f.r));
    cv::rectangle(img, f.r, kBlack, 1);

    // y label, rotated, left of the tick labels.
    const cv::Size ls = cv::getTextSize(p.y_label, kFont, 0.6, 1, &base);
    cv::Mat lab(ls.height + 10, ls.width + 4, CV_8UC3, kWhite);
    cv::putText(lab, p.y_label, {2, ls.height + 2}, kFont, 0.6, kBlack, 1, cv::LINE_AA);
    cv::Mat rot;
    cv::rotate(lab, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int lx = 12, ly = f.r.y + std::max(0, (f.r.height - rot.rows) / 2);
    if (ly + rot.rows <= img.rows && lx + rot.cols <= img.cols) rot.copyTo(img(cv::Rect(lx, ly, rot.cols, rot.rows)));

    // Legend right of the panel: series, then markers and spans (one entry per label).
    int ly2 = f.r.y + 16;
    const int lx2 = f.r.x + f.r.width + 15;
    auto entry = [&](const std::string& text, const cv::Scalar& c, int kind) {
      if (text.empty()) return;
      if (kind == 0) cv::line(img, {lx2, ly2 - 5}, {lx2 + 30, ly2 - 5}, c, 3, cv::LINE_AA);
      else if (kind == 1) dashed_line(img, {lx2, ly2 - 5}, {lx2 + 30, ly2 - 5}, c, 2);
      else cv::rectangle(img, {lx2, ly2 - 12}, {lx2 + 30, ly2 + 2}, c, cv::FILLED);
      cv::putText(img, text, {lx2 + 38, ly2}, kFont, 0.5, kBlack, 1, cv::LINE_AA);
      ly2 += 24;
    };
    for (const auto& s : p.series) entry(s.label, s.colour, s.dashed ? 1 : 0);
    std::set<std::string> seen;
    for (const auto& m : p.markers)
      if (seen.insert(m.label).second) entry(m.label, m.colour, 1);
    for (const auto& sp : p.spans)
      if (seen.insert(sp.label).second) entry(sp.label, sp.colour, 2);

    if (k + 1 == static_cast<int>(spec.panels.size())) {
      const cv::Size xs = cv::getTextSize(spec.x_label, kFont, 0.6, 1, &base);
      cv::putText(img, spec.x_label, {f.r.x + (f.r.width - xs.width) / 2, f.r.y + f.r.height + 52},
                  kFont, 0.6, kBlack, 1, cv::LINE_AA);
    }
  }
  return img;
}

}  // namespace ssm::tools
