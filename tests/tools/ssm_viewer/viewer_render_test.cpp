// ssm_viewer: renders frames from a small synthetic log with known content in the
// reference cell and checks the colour of pixels at places computed by hand.
//
// View: protected area [-4.5, 4.5]^2 plus 0.5 m margin -> x, y in [-5, 5], 90 px/m,
// so world (x, y) is pixel ((x + 5) * 90, (5 - y) * 90). Everything is placed off
// the 0.5 m grid lines so that grid pixels do not interfere.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "log_render.hpp"
#include "render.hpp"
#include "tools/synthetic_log.hpp"
#include "ssm/laser_scan_t.hpp"
#include "ssm/occlusion_map_t.hpp"
#include "ssm/robot_circles_t.hpp"
#include "ssm/track_list_t.hpp"

namespace fs = std::filesystem;
using ssm::test::kT0;
using ssm::test::write_event;
namespace colours = ssm::tools::colours;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ssm_viewer_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

ssm::core::CellConfig reference_cell() {
  return ssm::core::load_cell_file(fs::path(SSM_SOURCE_DIR) / "config/cells/nist_testbed.yaml");
}

cv::Point px(double x, double y) {
  return {static_cast<int>(std::lround((x + 5.0) * 90.0)), static_cast<int>(std::lround((5.0 - y) * 90.0))};
}

cv::Vec3b bgr(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

bool close(const cv::Vec3b& a, const cv::Vec3b& b, int tol) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(int(a[i]) - int(b[i])) > tol) return false;
  return true;
}

// True when some pixel within 1 px of p has colour c (anti-aliased lines).
bool near_colour(const cv::Mat& img, cv::Point p, const cv::Scalar& c, int tol = 12) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (close(img.at<cv::Vec3b>(p.y + dy, p.x + dx), bgr(c), tol)) return true;
  return false;
}

// Fraction of points on a circle (world centre, radius) that have colour c nearby.
double on_circle(const cv::Mat& img, double x, double y, double r, const cv::Scalar& c) {
  int hit = 0;
  const int n = 72;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    if (near_colour(img, px(x + r * std::cos(a), y + r * std::sin(a)), c)) ++hit;
  }
  return static_cast<double>(hit) / n;
}

cv::Vec3b blend(const cv::Scalar& fill) {  // fill over the white background
  const double a = colours::occlusion_alpha;
  cv::Vec3b out;
  for (int i = 0; i < 3; ++i) out[i] = static_cast<uchar>(std::lround(a * fill[i] + (1 - a) * 255.0));
  return out;
}

ssm::polygon_t square(int8_t kind, double x0, double y0, double side) {
  ssm::polygon_t p{};
  p.kind = kind;
  p.npoints = 4;
  p.x_m = {x0, x0 + side, x0 + side, x0};
  p.y_m = {y0, y0, y0 + side, y0 + side};
  return p;
}

// A STOP decided by human 3 at (0.25, 1.75) (body 0.2 m, S 1.2 m) against the tool
// circle at (-1.75, -1.75) (0.2 m, S 1.3 m); a static occluded square at
// [2.6, 3.4]^2, a dynamic one at [-3.4, -2.6] x [2.6, 3.4]; one scan point of the
// left scanner (-2.3, 0) at (-1.25, 0.25).
void write_scene_log(const std::string& path, int8_t state) {
  lcm::LogFile log(path, "w");
  if (!log.good()) throw std::runtime_error("cannot create " + path);
  ssm::laser_scan_t scan{};
  scan.utime = kT0;
  scan.scanner_id = "left";
  scan.angle_min_rad = std::atan2(0.25, 1.05);
  scan.angle_increment_rad = 0.01;
  scan.range_min_m = 0.05;
  scan.range_max_m = 20.0;
  scan.nranges = 1;
  scan.ranges_m = {static_cast<float>(std::hypot(1.05, 0.25))};
  write_event(log, "SCAN_left", kT0, scan);

  ssm::track_list_t tl{};
  tl.utime = kT0;
  tl.tracker_name = "legs";
  tl.ntracks = 1;
  tl.tracks.resize(1);
  tl.tracks[0].id = 3;
  tl.tracks[0].state = ssm::track_t::STATE_CONFIRMED;
  tl.tracks[0].x_m = 0.25;
  tl.tracks[0].y_m = 1.75;
  tl.tracks[0].radius_m = 0.2;
  write_event(log, "TRACKS", kT0, tl);

  ssm::occlusion_map_t om{};
  om.utime = kT0;
  om.npolygons = 2;
  om.polygons = {square(ssm::polygon_t::KIND_STATIC, 2.6, 2.6, 0.8), square(ssm::polygon_t::KIND_DYNAMIC, -3.4, 2.6, 0.8)};
  write_event(log, "OCCLUSION", kT0, om);

  ssm::robot_circles_t rc{};
  rc.utime = kT0;
  rc.ncircles = 1;
  rc.circles.resize(1);
  rc.circles[0].name = "tool";
  rc.circles[0].x_m = -1.75;
  rc.circles[0].y_m = -1.75;
  rc.circles[0].radius_m = 0.2;
  write_event(log, "ROBOT_CIRCLES", kT0, rc);

  ssm::ssm_status_t st{};
  st.utime = kT0;
  st.mode = ssm::ssm_status_t::MODE_DYNAMIC;
  st.state = state;
  st.reason = "human 3 inside S";
  st.npairs = 2;
  st.pairs.resize(2);
  st.pairs[0].object_id = 3;  // the closer pair: decides both circles
  st.pairs[0].robot_circle = "tool";
  st.pairs[0].distance_m = 1.0;
  st.pairs[0].separation_m = 1.2;
  st.pairs[1].object_id = 3;
  st.pairs[1].robot_circle = "tool";
  st.pairs[1].distance_m = 5.0;
  st.pairs[1].separation_m = 1.3;  // larger margin: not drawn
  st.decisive_pair = 0;
  st.min_margin_m = -0.2;
  write_event(log, "SSM_STATUS", kT0, st);
  // A later event so that the log spans half a second.
  write_event(log, "SSM_STATUS", kT0 + 500'000, st);
}

cv::Mat last_frame(const fs::path& dir) {
  cv::Mat img;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") {
      cv::Mat f = cv::imread(e.path().string());
      if (img.empty() || e.path().filename() == "frame_000005.png") img = f;
    }
  return img;
}

TEST(ViewerRender, FrameFromKnownLog) {
  const fs::path dir = scratch("frame");
  write_scene_log((dir / "scene.lcm").string(), ssm::ssm_status_t::STATE_STOP);
  ssm::tools::RenderOptions opt;  // 10 fps, 90 px/m
  const auto r = ssm::tools::render_log(dir / "scene.lcm", reference_cell(), dir / "frames", opt);
  EXPECT_EQ(r.frames, 6);  // t = 0, 0.1, ..., 0.5 s
  EXPECT_EQ(r.events, 6);
  EXPECT_EQ(r.decode_errors, 0);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000005.png"));
  const cv::Mat img = last_frame(dir / "frames");
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900 + 330);
  EXPECT_EQ(img.rows, 900);

  // Empty floor is white.
  EXPECT_EQ(img.at<cv::Vec3b>(px(-3.75, -3.75)), bgr(colours::background));
  // Occluded regions: semi-transparent yellow (static) and red (dynamic) fills.
  EXPECT_TRUE(close(img.at<cv::Vec3b>(px(2.75, 2.75)), blend(colours::static_occlusion), 2));
  EXPECT_TRUE(close(img.at<cv::Vec3b>(px(3.25, 3.25)), blend(colours::static_occlusion), 2));
  EXPECT_TRUE(close(img.at<cv::Vec3b>(px(-2.75, 2.75)), blend(colours::dynamic_occlusion), 2));
  EXPECT_EQ(img.at<cv::Vec3b>(px(2.25, 2.75)), bgr(colours::background));  // just outside
  // Human: body circle (0.2 m) and outer circle S = 1.2 m of its closest pair.
  EXPECT_GT(on_circle(img, 0.25, 1.75, 0.2, colours::human), 0.9);
  EXPECT_GT(on_circle(img, 0.25, 1.75, 1.2, colours::human_separation), 0.7);
  EXPECT_LT(on_circle(img, 0.25, 1.75, 1.3, colours::human_separation), 0.1);
  EXPECT_EQ(img.at<cv::Vec3b>(px(0.25, 1.75)), bgr(colours::background));  // inside the body
  // Robot tool circle (0.2 m) and its dashed outer circle S = 1.2 m.
  EXPECT_GT(on_circle(img, -1.75, -1.75, 0.2, colours::robot), 0.9);
  const double dashed = on_circle(img, -1.75, -1.75, 1.2, colours::separation);
  EXPECT_GT(dashed, 0.3);
  EXPECT_LT(dashed, 0.8);  // dashed, not solid
  // The scan point of the left scanner.
  EXPECT_TRUE(close(img.at<cv::Vec3b>(px(-1.25, 0.25)), bgr(ssm::tools::scanner_colour(0)), 3));
  // The lamp is red: STOP.
  ssm::tools::ViewParams view;
  view.x_min_m = -5, view.x_max_m = 5, view.y_min_m = -5, view.y_max_m = 5;
  EXPECT_EQ(img.at<cv::Vec3b>(ssm::tools::lamp_centre(view)), bgr(colours::lamp_stop));
  if (!std::getenv("SSM_KEEP_TEST_FILES")) fs::remove_all(dir);
}

TEST(ViewerRender, LampColours) {
  const auto cell = reference_cell();
  ssm::tools::Scene s = ssm::tools::scene_from_cell(cell);
  const auto view = ssm::tools::fit_view(s);
  const cv::Point lamp = ssm::tools::lamp_centre(view);
  const std::pair<ssm::tools::Lamp, cv::Scalar> cases[] = {{ssm::tools::Lamp::run, colours::lamp_run},
                                                           {ssm::tools::Lamp::slow, colours::lamp_slow},
                                                           {ssm::tools::Lamp::stop, colours::lamp_stop},
                                                           {ssm::tools::Lamp::unknown, colours::lamp_unknown}};
  for (const auto& [l, c] : cases) {
    s.lamp = l;
    const cv::Mat img = ssm::tools::render_scene(s, view);
    EXPECT_EQ(img.at<cv::Vec3b>(lamp), bgr(c));
  }
  // Background objects: the columns at (+-2.5, 0), r 0.15, are filled grey.
  const cv::Mat img = ssm::tools::render_scene(s, view);
  EXPECT_TRUE(close(img.at<cv::Vec3b>(px(2.5, 0.05)), bgr(colours::static_object), 2));
  EXPECT_TRUE(close(img.at<cv::Vec3b>(px(-2.45, -0.05)), bgr(colours::static_object), 2));
}

TEST(ViewerRender, StaleDataIsNotDrawn) {
  const fs::path dir = scratch("stale");
  write_scene_log((dir / "scene.lcm").string(), ssm::ssm_status_t::STATE_RUN);
  ssm::tools::SceneBuilder b(reference_cell(), 1.0);
  lcm::LogFile log((dir / "scene.lcm").string(), "r");
  while (const lcm::LogEvent* ev = log.readNextEvent())
    if (ev->timestamp == kT0) {
      ASSERT_TRUE(b.on_message(ev->channel, ev->data, ev->datalen));
    }
  const auto fresh = b.scene(kT0 + 200'000, kT0);
  ASSERT_EQ(fresh.humans.size(), 1u);
  ASSERT_TRUE(fresh.humans[0].separation_m.has_value());
  EXPECT_DOUBLE_EQ(*fresh.humans[0].separation_m, 1.2);
  EXPECT_EQ(fresh.lamp, ssm::tools::Lamp::run);
  EXPECT_EQ(fresh.mode, "dynamic");
  EXPECT_EQ(fresh.occlusions.size(), 2u);
  const auto stale = b.scene(kT0 + 1'500'000, kT0);
  EXPECT_TRUE(stale.humans.empty());
  EXPECT_TRUE(stale.robot.empty());
  EXPECT_TRUE(stale.occlusions.empty());
  EXPECT_EQ(stale.lamp, ssm::tools::Lamp::unknown);
  // A corrupt payload is reported, not a crash.
  const std::string junk(16, '\x7f');
  EXPECT_FALSE(b.on_message("TRACKS", junk.data(), static_cast<int>(junk.size())));
  fs::remove_all(dir);
}

#ifdef SSM_VIEWER_BIN
TEST(ViewerRender, BinaryRendersVideo) {
  const fs::path dir = scratch("video");
  write_scene_log((dir / "scene.lcm").string(), ssm::ssm_status_t::STATE_SLOW);
  const std::string cmd = std::string(SSM_VIEWER_BIN) + " --config " + SSM_SOURCE_DIR +
                          "/config/cells/nist_testbed.yaml --render " + (dir / "scene.lcm").string() +
                          " --out " + (dir / "v.avi").string() + " --log-level warn";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 0);
  EXPECT_GT(fs::file_size(dir / "v.avi"), 10'000u);
  // A missing log is a clear error, exit 2.
  const int rc2 = std::system((std::string(SSM_VIEWER_BIN) + " --config " + SSM_SOURCE_DIR +
                               "/config/cells/nist_testbed.yaml --render /nonexistent.lcm --out " +
                               (dir / "x").string() + " --log-level off 2>/dev/null")
                                  .c_str());
  EXPECT_EQ(WEXITSTATUS(rc2), 2);
  fs::remove_all(dir);
}
#endif

}  // namespace
