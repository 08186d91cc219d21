#pragma once
// Draws a Scene as a top view of the cell with a metre grid, like the NIST
// testbed's display: scan points per scanner colour, the cell's static objects
// (the background), humans and robot circles with inner and outer circles,
// occluded regions (static yellow, dynamic red), the monitor's lamp and text.
#include <opencv2/core.hpp>

#include "scene.hpp"

namespace ssm::tools {

struct ViewParams {
  double x_min_m = -5.0, x_max_m = 5.0;   // the part of the plane shown
  double y_min_m = -4.0, y_max_m = 4.0;
  double px_per_m = 90.0;
  int panel_width_px = 330;               // text panel right of the map
};

// Fits the view to the protected area (or the scanners) with a margin.
ViewParams fit_view(const Scene& scene, double px_per_m = 90.0);

// Colours (BGR) and fill opacity: public so that tests can check pixels.
namespace colours {
inline const cv::Scalar background{255, 255, 255};
inline const cv::Scalar grid{228, 228, 228};
inline const cv::Scalar static_object{120, 120, 120};
inline const cv::Scalar human{200, 60, 0};
inline const cv::Scalar human_separation{160, 0, 120};
inline const cv::Scalar robot{40, 40, 40};
inline const cv::Scalar separation{0, 140, 255};
inline const cv::Scalar static_occlusion{0, 215, 255};   // yellow
inline const cv::Scalar dynamic_occlusion{0, 0, 255};    // red
inline const cv::Scalar lamp_run{0, 190, 0};
inline const cv::Scalar lamp_slow{0, 215, 255};
inline const cv::Scalar lamp_stop{0, 0, 230};
inline const cv::Scalar lamp_unknown{150, 150, 150};
constexpr double occlusion_alpha = 0.45;
}  // namespace colours

const cv::Scalar& scanner_colour(int index);

// Pixel of a point of the plane (x right, y up).
cv::Point world_to_pixel(const ViewParams& v, core::Point2 p);
// Centre of the state lamp in the panel.
cv::Point lamp_centre(const ViewParams& v);
cv::Size image_size(const ViewParams& v);

cv::Mat render_scene(const Scene& scene, const ViewParams& view);

}  // namespace ssm::tools
