// ssm_health_wait: blocks until a HEALTH message from a given process (and
// optionally instance) arrives, or lists every process heard for a while. The
// launcher (launch_scripts/ssm_launch) uses it for `wait_for: {health: NAME}`
// and for `status`.
//   ssm_health_wait --process NAME [--instance I] [--timeout-s T] [--min-level-ok]
//   ssm_health_wait --list [--timeout-s T]
// Exit: 0 seen, 1 timeout, 2 bad usage / no LCM.
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <map>
#include <string>

#include "ssm/common/lcm_decode.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/common/process.hpp"
#include "ssm/health_t.hpp"

namespace {

struct Seen {
  int count = 0;
  int8_t level = 0;
  std::string text;
};

struct Listener {
  std::string process, instance, channel;
  bool need_ok = false;
  bool matched = false;
  std::map<std::string, Seen> seen;  // "process/instance"
  long decode_errors = 0;
  void on(const lcm::ReceiveBuffer* rb, const std::string&) {
    ssm::health_t h;
    if (!ssm::common::decode_lcm(h, rb->data, rb->data_size)) {
      ++decode_errors;
      return;
    }
    auto& s = seen[h.process + "/" + h.instance];
    ++s.count, s.level = h.level, s.text = h.status_text;
    if (!process.empty() && h.process == process && (instance.empty() || h.instance == instance) &&
        (!need_ok || h.level == ssm::health_t::LEVEL_OK))
      matched = true;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Waits for HEALTH from a process (exit 0 when heard, 1 on timeout), or lists who is heard."};
  ssm::common::CommonOptions common;
  ssm::common::add_common_options(app, common);
  Listener l;
  double timeout_s = 10.0;
  bool list = false;
  l.channel = "HEALTH";
  app.add_option("--process", l.process, "process name as published in health_t.process");
  app.add_option("--instance", l.instance, "also require this instance");
  app.add_flag("--min-level-ok", l.need_ok, "only a HEALTH with level OK counts");
  app.add_flag("--list", list, "listen for --timeout-s and print every process/instance heard");
  app.add_option("--timeout-s", timeout_s, "give up after this long [s]")->capture_default_str()->check(CLI::Range(0.0, 3600.0));
  app.add_option("--channel", l.channel, "health channel")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  ssm::common::setup_logging("ssm_health_wait", common.log_level);
  ssm::common::install_signal_handlers();
  if (!list && l.process.empty()) {
    spdlog::error("give --process NAME or --list");
    return 2;
  }
  lcm::LCM lcm(ssm::common::resolve_lcm_url(common.lcm_url));
  if (!lcm.good()) {
    spdlog::error("cannot open LCM");
    return 2;
  }
  lcm.subscribe(l.channel, &Listener::on, &l);
  ssm::common::SystemClock clock;
  const auto deadline = clock.now_mono() + ssm::core::s_to_us(timeout_s);
  while (!ssm::common::shutdown_requested() && clock.now_mono() < deadline) {
    lcm.handleTimeout(20);
    if (!list && l.matched) return 0;
  }
  if (list) {
    static const char* levels[] = {"ok", "warn", "error"};
    for (const auto& [k, s] : l.seen)
      std::printf("%-40s %4d msgs  %-5s %s\n", k.c_str(), s.count, s.level >= 0 && s.level <= 2 ? levels[s.level] : "?",
                  s.text.c_str());
    return l.seen.empty() ? 1 : 0;
  }
  spdlog::warn("no HEALTH from {}{} within {} s", l.process, l.instance.empty() ? "" : "/" + l.instance, timeout_s);
  return 1;
}
