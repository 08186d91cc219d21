// ssm_replay: plays an LCM event log back onto LCM (see logger/README.md).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "ssm/common/auth_config.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/common/process.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/replayer.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{"Replays an LCM event log on LCM, paced by the recorded timestamps."};
  common::CommonOptions common_opts;
  logger::ReplayOptions opts;
  std::string file, resign_key_file;
  bool fast = false, salvage = false;
  app.add_option("FILE", file, "LCM event log")->required()->check(CLI::ExistingFile);
  app.add_option("--speed", opts.speed, "Playback speed factor (2 = twice as fast; 0 = as fast as possible)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_flag("--fast", fast, "As fast as possible (same as --speed 0)");
  app.add_option("--start", opts.start_s, "Start at this time, seconds from the log's first event")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--end", opts.end_s, "Stop after this time, seconds from the log's first event (default: end)");
  app.add_option("--channels", opts.channels, "Play only channels whose whole name matches this regex");
  app.add_option("--exclude", opts.exclude, "Do not play channels whose whole name matches this regex");
  app.add_option("--remap", opts.remap, "Publish channel FROM as TO (FROM=TO, exact names; repeatable)");
  app.add_flag("--salvage", salvage, "Play a corrupt log up to its first bad event instead of refusing it");
  app.add_flag("--loop", opts.loop, "Start over at the end (the selected range), until stopped");
  app.add_option("--resign", resign_key_file,
                 "Bench work: re-sign every safety message with this key (fresh sender_seq, sent_utime = now, "
                 "utimes moved to the replay's time) so that a live cell accepts it; without it the recorded "
                 "bytes go out unchanged and a live cell rejects them")
      ->check(CLI::ExistingFile);
  app.add_option("--health-hz", opts.health_rate_hz, "HEALTH publishing rate, 1-10 Hz")->capture_default_str()
      ->check(CLI::Range(1.0, 10.0));
  common::add_common_options(app, common_opts);
  CLI11_PARSE(app, argc, argv);
  common::setup_logging("ssm_replay", common_opts.log_level);
  if (fast) opts.speed = 0;

  common::install_signal_handlers();
  lcm::LCM lcm(common::resolve_lcm_url(common_opts.lcm_url));
  if (!lcm.good()) {
    spdlog::critical("cannot open LCM ({})", common::resolve_lcm_url(common_opts.lcm_url));
    return 1;
  }
  common::SystemClock clock;
  try {
    if (!resign_key_file.empty()) opts.resign_key = common::load_key_or_throw(resign_key_file);
    const logger::LogReader reader(file, logger::LogReader::Options{salvage});
    if (!reader.corruption().empty()) spdlog::error("{} (playing the {} events before it)", reader.corruption(), reader.size());
    if (reader.truncated_tail_bytes())
      spdlog::warn("{}: last {} bytes are a cut-off event; playing the {} whole events", file,
                   reader.truncated_tail_bytes(), reader.size());
    logger::Replayer replay(lcm, clock, reader, opts);
    spdlog::info("{}: {} events, {:.3f} s; playing {} selected events at speed {}", file, reader.size(),
                 reader.duration_s(), replay.selected(), opts.speed);
    if (replay.selected() == 0)
      spdlog::warn("{}: no event on the selected channels in [{}, {}] s (the log lasts {:.3f} s)", file, opts.start_s,
                   opts.end_s, reader.duration_s());
    if (opts.resign_key)
      spdlog::info("re-signing the safety messages with {} (sender names as recorded)", resign_key_file);
    else
      spdlog::info("publishing the recorded bytes unchanged (old tags, seqs and utimes: a live cell rejects "
                   "them; --resign KEYFILE for bench work)");
    if (opts.resign_key && opts.speed != 1.0)
      spdlog::warn("--resign at speed {}: message stamps follow the replay's pace, their spacing is scaled", opts.speed);
    while (!common::shutdown_requested()) {
      const auto next = replay.step();
      replay.publish_health();
      if (!next) break;
      // Sleep until the next event (monotonic), but wake at least every 50 ms for HEALTH and signals.
      const int64_t wait_us = std::clamp<int64_t>(*next - clock.now_mono(), 0, 50'000);
      if (wait_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(wait_us));
    }
    spdlog::info("published {} events ({} loops)", replay.published(), replay.loops_done());
    if (opts.resign_key)
      spdlog::info("re-signed {} messages; {} of a signed type did not decode and went out unchanged",
                   replay.resigned(), replay.resign_errors());
    return 0;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 2;
  }
}
