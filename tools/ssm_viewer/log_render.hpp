#pragma once
// Renders frames from an LCM log: a PNG sequence into a directory, or a video
// (FILE.mp4 with the mp4v codec, FILE.avi with MJPG) through cv::VideoWriter.
// Needs no display.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "render.hpp"
#include "scene_builder.hpp"

namespace ssm::tools {

struct RenderOptions {
  double fps = 10.0;                 // frames per second of log time
  std::optional<double> start_s;     // from the log's first event
  std::optional<double> end_s;
  double px_per_m = 90.0;
  ViewerChannels channels;
};

struct RenderResult {
  int frames = 0;
  std::int64_t events = 0;
  std::int64_t decode_errors = 0;
  std::int64_t unknown_scanners = 0;
};

// Throws std::runtime_error when the log cannot be read or the output written.
RenderResult render_log(const std::filesystem::path& log, const core::CellConfig& cell,
                        const std::filesystem::path& out, const RenderOptions& opt);

}  // namespace ssm::tools
