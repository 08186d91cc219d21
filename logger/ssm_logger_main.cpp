// ssm_logger: records LCM traffic to an LCM event log (see logger/README.md).
#include <spdlog/spdlog.h>

#include <filesystem>

#include "ssm/common/clock.hpp"
#include "ssm/common/process.hpp"
#include "ssm/common/process_memory.hpp"
#include "ssm/logger/lcm_url.hpp"
#include "ssm/logger/recorder.hpp"

int main(int argc, char** argv) {
  using namespace ssm;
  CLI::App app{"Records LCM messages to a standard LCM event log (readable by lcm-logplayer and lcm-spy)."};
  common::CommonOptions common_opts;
  logger::RecorderOptions opts;
  std::string output;
  double split_mb = 0;
  std::size_t queue_mb = opts.queue_bytes >> 20;
  double recv_buf_mb = 4;
  app.add_option("-o,--output", output, "Log file to create; an existing file is never overwritten")->required();
  app.add_option("--channels", opts.channels, "Record only channels whose whole name matches this regex (default: all)");
  app.add_option("--exclude", opts.exclude, "Do not record channels whose whole name matches this regex");
  app.add_option("--split-mb", split_mb,
                 "Start a new file every N MB (10^6 bytes): FILE.0001, FILE.0002, ... (default 0: one file)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--queue-size", opts.queue_events, "Events the writer queue holds before it drops (and counts) new ones")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--queue-mb", queue_mb, "Payload MiB the writer queue holds before it drops new events")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--flush-ms", opts.flush_ms, "Flush the file at least this often (ms)")->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--health-hz", opts.health_rate_hz, "HEALTH publishing rate, 1-10 Hz")->capture_default_str()
      ->check(CLI::Range(1.0, 10.0));
  app.add_option("--recv-buf-mb", recv_buf_mb,
                 "Kernel UDP receive buffer to ask for, MiB, added to a udpm:// URL without recv_buf_size "
                 "(the kernel caps it at net.core.rmem_max; 0 = leave LCM's default)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  common::add_common_options(app, common_opts);
  CLI11_PARSE(app, argc, argv);
  common::setup_logging("ssm_logger", common_opts.log_level);
  common::prepare_process_memory_logged("ssm_logger");
  opts.output = output;
  opts.split_bytes = static_cast<uint64_t>(split_mb * 1e6);
  opts.queue_bytes = queue_mb << 20;

  common::install_signal_handlers();
  const std::string url = logger::with_recv_buf_size(common::resolve_lcm_url(common_opts.lcm_url),
                                                     static_cast<std::size_t>(recv_buf_mb * (1 << 20)));
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    spdlog::critical("cannot open LCM ({})", url);
    return 1;
  }
  common::SystemClock clock;
  try {
    logger::Recorder recorder(lcm, clock, opts);
    while (!common::shutdown_requested()) {
      lcm.handleTimeout(50);
      recorder.poll();
    }
    recorder.stop();
    const auto s = recorder.stats();
    return s.write_errors > 0 ? 3 : 0;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 2;
  }
}
