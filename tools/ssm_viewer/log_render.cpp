#include "log_render.hpp"

#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <stdexcept>

namespace ssm::tools {
namespace {

class FrameSink {
 public:
  FrameSink(const std::filesystem::path& out, double fps, cv::Size size) : out_(out) {
    const std::string ext = out.extension().string();
    if (ext == ".mp4" || ext == ".avi") {
      const int fourcc = ext == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                       : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
      if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
      video_.open(out.string(), fourcc, fps, size);
      if (!video_.isOpened()) throw std::runtime_error("cannot open video writer for " + out.string());
    } else {
      std::filesystem::create_directories(out);
    }
  }
  void write(const cv::Mat& frame) {
    if (video_.isOpened()) {
      video_.write(frame);
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", n_);
      if (!cv::imwrite((out_ / name).string(), frame)) throw std::runtime_error("cannot write " + (out_ / name).string());
    }
    ++n_;
  }
  int frames() const { return n_; }

 private:
  std::filesystem::path out_;
  cv::VideoWriter video_;
  int n_ = 0;
};

}  // namespace

RenderResult render_log(const std::filesystem::path& log, const core::CellConfig& cell,
                        const std::filesystem::path& out, const RenderOptions& opt) {
  if (!std::filesystem::is_regular_file(log)) throw std::runtime_error("cannot read log " + log.string());
  lcm::LogFile file(log.string(), "r");
  if (!file.good()) throw std::runtime_error("cannot open log " + log.string());
  if (!(opt.fps > 0)) throw std::runtime_error("--fps must be > 0");

  SceneBuilder builder(cell);
  builder.channels = opt.channels;
  const ViewParams view = fit_view(scene_from_cell(cell), opt.px_per_m);
  FrameSink sink(out, opt.fps, image_size(view));
  const core::DurationUs period = core::s_to_us(1.0 / opt.fps);

  RenderResult res;
  core::TimeUs start = 0, next = 0, stop = 0;
  bool first = true;
  auto emit_until = [&](core::TimeUs t) {
    while (next <= t && next <= stop) {
      sink.write(render_scene(builder.scene(next, start), view));
      next += period;
    }
  };
  core::TimeUs last = 0;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (first) {
      start = ev->timestamp;
      next = start + core::s_to_us(opt.start_s.value_or(0.0));
      stop = opt.end_s ? start + core::s_to_us(*opt.end_s) : INT64_MAX;
      first = false;
    }
    ++res.events;
    // Frames up to just before this event show the state before it.
    if (ev->timestamp > next) emit_until(ev->timestamp - 1);
    if (!builder.on_message(ev->channel, ev->data, static_cast<int>(ev->datalen))) ++res.decode_errors;
    last = ev->timestamp;
    if (ev->timestamp > stop) break;
  }
  if (!first) emit_until(std::min(last, stop));
  res.frames = sink.frames();
  res.unknown_scanners = builder.unknown_scanners();
  return res;
}

}  // namespace ssm::tools
