// ssm_viewer: the cell seen from above, live from LCM or rendered from a log.
#include <lcm/lcm-cpp.hpp>
#include <opencv2/highgui.hpp>
#include <spdlog/spdlog.h>

#include <cstdlib>

#include "log_render.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/common/health.hpp"
#include "ssm/common/process.hpp"

namespace {

int run_live(const ssm::core::CellConfig& cell, const std::string& url, const ssm::tools::ViewerChannels& ch,
             double px_per_m) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    spdlog::error("no display (DISPLAY unset): use --render LOG --out DIR|FILE.mp4 instead");
    return 2;
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    spdlog::error("cannot open LCM ({})", url.empty() ? "default URL" : url);
    return 2;
  }
  ssm::tools::SceneBuilder builder(cell);
  builder.channels = ch;
  ssm::common::SystemClock clock;
  ssm::common::HealthReporter health(lcm, "ssm_viewer", "live");
  struct Handler {
    ssm::tools::SceneBuilder* b;
    ssm::common::HealthReporter* h;
    void on(const lcm::ReceiveBuffer* rb, const std::string& channel) {
      if (!b->on_message(channel, rb->data, static_cast<int>(rb->data_size))) {
        h->count("decode_errors");
        spdlog::warn("{}: cannot decode message ({} bytes), skipped", channel, rb->data_size);
      }
    }
  } handler{&builder, &health};
  lcm.subscribe(".*", &Handler::on, &handler);
  const auto view = ssm::tools::fit_view(ssm::tools::scene_from_cell(cell), px_per_m);
  const auto start = clock.now_utime();
  cv::namedWindow("ssm_viewer", cv::WINDOW_AUTOSIZE);
  auto next_frame_mono = clock.now_mono();
  while (!ssm::common::shutdown_requested()) {
    lcm.handleTimeout(10);
    health.maybe_publish(clock);
    if (clock.now_mono() < next_frame_mono) continue;
    next_frame_mono = clock.now_mono() + 50'000;  // 20 frames per second
    const auto now = clock.now_utime();  // the messages' stamps are epoch time
    cv::imshow("ssm_viewer", ssm::tools::render_scene(builder.scene(now, start), view));
    const int key = cv::waitKey(1);
    if (key == 'q' || key == 27) break;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Top view of the SSM cell: scans, humans, robot circles, occlusions, the monitor's lamp.\n"
      "Live from LCM:   ssm_viewer [--lcm-url URL] [--config CELL]\n"
      "From a log:      ssm_viewer --render LOG --out DIR|FILE.mp4|FILE.avi [--fps N] [--start S --end S]"};
  ssm::common::CommonOptions common;
  ssm::common::add_common_options(app, common);
  std::string config = "config/cells/nist_testbed.yaml", render, out;
  ssm::tools::RenderOptions opt;
  double start = -1, end = -1;
  app.add_option("--config", config, "cell configuration (scanner poses, static objects, protected area)")
      ->capture_default_str();
  app.add_option("--render", render, "render frames from this LCM log instead of a live window");
  app.add_option("--out", out, "with --render: a directory (PNG frames) or FILE.mp4 / FILE.avi");
  app.add_option("--fps", opt.fps, "frames per second of log time")->capture_default_str()->check(CLI::Range(0.1, 200.0));
  app.add_option("--start", start, "first frame, seconds from the log's start")->check(CLI::NonNegativeNumber);
  app.add_option("--end", end, "last frame, seconds from the log's start")->check(CLI::NonNegativeNumber);
  app.add_option("--px-per-m", opt.px_per_m, "scale of the map")->capture_default_str()->check(CLI::Range(10.0, 400.0));
  app.add_option("--tracks-channel", opt.channels.tracks, "track list channel")->capture_default_str();
  app.add_option("--occlusion-channel", opt.channels.occlusion, "occlusion channel")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  ssm::common::setup_logging("ssm_viewer", common.log_level);
  ssm::common::install_signal_handlers();

  ssm::core::CellConfig cell;
  try {
    cell = ssm::core::load_cell_file(config);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  if (render.empty()) {
    if (!out.empty()) spdlog::warn("--out is only used with --render");
    return run_live(cell, ssm::common::resolve_lcm_url(common.lcm_url), opt.channels, opt.px_per_m);
  }
  if (out.empty()) {
    spdlog::error("--render needs --out DIR|FILE.mp4");
    return 2;
  }
  if (start >= 0) opt.start_s = start;
  if (end >= 0) opt.end_s = end;
  if (opt.start_s && opt.end_s && *opt.end_s < *opt.start_s) {
    spdlog::error("--end ({}) is before --start ({})", *opt.end_s, *opt.start_s);
    return 2;
  }
  try {
    const auto r = ssm::tools::render_log(render, cell, out, opt);
    if (r.decode_errors) spdlog::warn("{} events could not be decoded (skipped)", r.decode_errors);
    if (r.unknown_scanners) spdlog::warn("{} scans from scanners not in {} (not drawn)", r.unknown_scanners, config);
    spdlog::info("wrote {} frames from {} events to {}", r.frames, r.events, out);
    return r.frames > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
