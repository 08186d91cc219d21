#pragma once
// Time charts drawn with OpenCV (no plotting library): stacked panels sharing
// the time axis, each with ticks, units, a legend; a title on top.
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ssm::tools {

struct PlotSeries {
  std::string label;
  cv::Scalar colour;                 // BGR
  std::vector<cv::Point2d> points;   // (t_s, value); a NaN value breaks the line
  bool step = false;                 // sample and hold between points
  bool dashed = false;
  int thickness = 2;
};

struct PlotMarker {                  // a vertical line at x, e.g. "stop issued"
  double x = 0.0;
  cv::Scalar colour;
  std::string label;                 // drawn in the legend once per label
};

struct PlotSpan {                    // a shaded x interval, e.g. an approach event
  double x0 = 0.0, x1 = 0.0;
  cv::Scalar colour;
  std::string label;
};

struct PlotPanel {
  std::string y_label;               // with units, e.g. "speed [m/s]"
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  std::vector<PlotSpan> spans;
  std::optional<double> y_min, y_max;  // else from the data
};

struct PlotSpec {
  std::string title;
  std::string x_label = "time since log start [s]";
  double x_min = 0.0, x_max = 1.0;
  std::vector<PlotPanel> panels;
  cv::Size size{1400, 900};
};

// Tick positions at 1, 2 or 5 x 10^k over [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 8);

cv::Mat render_plot(const PlotSpec& spec);

}  // namespace ssm::tools
