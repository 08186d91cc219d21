#include "driver_app.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "lcm_convert.hpp"

namespace ssm::scanner_driver {

using Session = core::ScannerSession;

namespace {

// A read takes at most this much (a 1081-beam telegram is ~10 KiB).
constexpr std::size_t kMaxReadBytes = 1u << 20;

core::ScannerSessionConfig session_config(const DriverOptions& o) {
  core::ScannerSessionConfig c;
  c.endpoint = o.host + ":" + std::to_string(o.port);
  c.protocol = o.protocol;
  c.backoff_initial_us = core::s_to_us(o.backoff_initial_s);
  c.backoff_max_us = core::s_to_us(o.backoff_max_s);
  c.stream_timeout_us = core::s_to_us(o.stream_timeout_s);
  c.max_drift_ppm = o.max_drift_ppm;
  return c;
}

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};

}  // namespace

DriverApp::DriverApp(lcm::LCM& lcm, const common::Clock& clock, DriverOptions options)
    : lcm_(lcm),
      clock_(clock),
      opt_(std::move(options)),
      where_(opt_.host + ":" + std::to_string(opt_.port)),
      scan_channel_(opt_.scan_channel()),
      session_(session_config(opt_), clock.now_mono()),
      health_(lcm, "scanner_driver", opt_.id, opt_.health_rate_hz),
      // A restarted driver continues above its old sequence numbers: it starts at its start-up time in us.
      signer_(opt_.sender_name(), opt_.key, clock.now_utime()) {
  for (const char* name : {"scans_published", "malformed_telegrams", "reconnects", "connect_failures",
                           "disconnects", "seq_gaps", "scan_gaps"})
    health_.count(name, 0.0);
  health_.set_level(ssm::health_t::LEVEL_ERROR, "not connected yet");
}

void DriverApp::run_once() {
  core::TimeUs now_mono = clock_.now_mono();
  // An attempt that is due starts now, so that this turn's poll waits for it.
  if (session_.state() == Session::State::kWaiting) carry_out(session_.tick(now_mono), now_mono);
  service_io(wait_for_io(now_mono));
  // After the reads: the stream is silent only if this turn brought nothing either.
  now_mono = clock_.now_mono();
  carry_out(session_.tick(now_mono), now_mono);
  update_health(clock_.now_mono());
}

void DriverApp::carry_out(const Session::Actions& actions, core::TimeUs now_mono) {
  for (const auto& action : actions) {
    std::visit(Overloaded{
                   [&](const Session::Connect&) { start_connect(now_mono); },
                   [&](const Session::Send& s) { send(s.bytes, now_mono); },
                   [&](const Session::Disconnect&) {
                     conn_.close();
                     update_health(now_mono);
                     health_.publish(clock_.now_utime(), now_mono);  // the gap shows at once, not at the next tick
                   },
                   [&](const Session::PublishScan& p) { publish_scan(p.scan); },
                   [&](const Session::Log& l) { log(l, now_mono); },
               },
               action);
  }
}

void DriverApp::start_connect(core::TimeUs now_mono) {
  const common::TcpStatus st =
      conn_.connect(opt_.host, opt_.port, now_mono, core::DurationUs{opt_.connect_timeout_ms} * 1000);
  if (st.ok()) carry_out(session_.on_connected(now_mono), now_mono);
  else if (st.closed()) carry_out(session_.on_disconnected(st.error, now_mono), now_mono);
  // kPending: this turn's poll waits for the handshake, service_io finishes it.
}

void DriverApp::send(const std::string& bytes, core::TimeUs now_mono) {
  const common::TcpStatus st = conn_.send(bytes);
  // A request never fills the queue; a failure means the connection is gone.
  if (!st.ok()) carry_out(session_.on_disconnected(st.error, now_mono), now_mono);
}

short DriverApp::wait_for_io(core::TimeUs now_mono) {
  if (conn_.is_open()) {
    pollfd p{conn_.fd(), conn_.poll_events(), 0};
    return ::poll(&p, 1, opt_.poll_ms) > 0 ? p.revents : 0;
  }
  // Waiting: sleep until the next attempt (or poll_ms), publishing HEALTH meanwhile.
  const core::DurationUs until_us = session_.next_attempt_mono_us() - now_mono;
  if (until_us > 0) {
    const auto wait_ms = std::clamp<core::DurationUs>(until_us / 1000, 1, opt_.poll_ms);
    ::usleep(static_cast<useconds_t>(wait_ms * 1000));
  }
  return 0;
}

void DriverApp::service_io(short revents) {
  if (conn_.state() == common::TcpConnection::State::kConnecting) {
    const core::TimeUs now_mono = clock_.now_mono();
    const common::TcpStatus st = conn_.update_connect(now_mono);
    if (st.ok()) carry_out(session_.on_connected(now_mono), now_mono);
    else if (st.closed()) carry_out(session_.on_disconnected(st.error, now_mono), now_mono);
    return;
  }
  if (!conn_.connected()) return;
  common::TcpStatus st;
  if (revents & POLLOUT) st = conn_.flush();
  read_buf_.clear();
  if (st.ok() && (revents & (POLLIN | POLLHUP | POLLERR))) st = conn_.read_available(read_buf_, kMaxReadBytes);
  const core::TimeUs arrival_utime = clock_.now_utime();
  const core::TimeUs arrival_mono = clock_.now_mono();
  // Bytes read before a close still count.
  if (!read_buf_.empty()) carry_out(session_.on_bytes(read_buf_, arrival_mono, arrival_utime), arrival_mono);
  if (st.closed()) carry_out(session_.on_disconnected(st.error, arrival_mono), arrival_mono);
}

void DriverApp::publish_scan(const core::StampedScan& scan) {
  ssm::laser_scan_t msg = to_lcm(scan.scan, opt_.id, ScanStamp{scan.host_utime, scan.device_us});
  if (opt_.range_min_m) msg.range_min_m = *opt_.range_min_m;
  if (opt_.range_max_m) msg.range_max_m = *opt_.range_max_m;
  signer_.publish(lcm_, scan_channel_, msg, clock_.now_utime());
  ++published_;
}

void DriverApp::log(const Session::Log& line, core::TimeUs now_mono) {
  if (!line.key.empty() && !log_limit_.allow(line.key, now_mono)) return;
  switch (line.level) {
    case Session::LogLevel::kDebug: spdlog::debug("{}", line.text); break;
    case Session::LogLevel::kInfo: spdlog::info("{}", line.text); break;
    case Session::LogLevel::kWarn: spdlog::warn("{}", line.text); break;
  }
}

void DriverApp::update_health(core::TimeUs now_mono) {
  // HEALTH counters follow the session's totals.
  const auto sync = [this](const char* name, std::uint64_t total) {
    health_.count(name, static_cast<double>(total) - health_.counter(name));
  };
  const auto sc = session_.stream_counters();
  const auto& c = session_.counters();
  sync("scans_published", published_);
  sync("malformed_telegrams", sc.malformed);
  sync("reconnects", c.reconnects);
  sync("connect_failures", c.connect_failures);
  sync("disconnects", c.disconnects);
  sync("seq_gaps", c.seq_gaps);
  sync("scan_gaps", c.scan_gaps);
  const double scan_age_s = session_.scan_age_s(now_mono);
  const double period_s = session_.period_s();
  health_.set("connected", session_.streaming() ? 1.0 : 0.0);
  health_.set("scan_age_s", scan_age_s);
  health_.set("last_gap_s", c.last_gap_s);
  health_.set("max_gap_s", c.max_gap_s);
  health_.set("clock_offset_us", static_cast<double>(session_.clock_offset_us()));
  health_.set("clock_resets", static_cast<double>(session_.clock_resets()));
  health_.set("garbage_bytes", static_cast<double>(sc.garbage_bytes));
  health_.set("device_errors", static_cast<double>(sc.device_errors));
  health_.set("extra_echoes", static_cast<double>(sc.extra_echoes));  // multi-echo: echoes after the first, not used
  health_.set("expected_rate_hz", period_s > 0 ? 1.0 / period_s : 0.0);

  if (!session_.streaming()) {
    // The connection's errors name host:port themselves.
    const std::string why = session_.last_error().empty() ? where_ + ": not connected yet" : session_.last_error();
    const std::string next =
        session_.state() == Session::State::kConnecting
            ? std::string("connecting")
            : fmt::format("retry in {:.1f} s", std::max(0.0, core::us_to_s(session_.next_attempt_mono_us() - now_mono)));
    health_.set_level(ssm::health_t::LEVEL_ERROR,
                      fmt::format("disconnected for {:.1f} s ({}); {}",
                                  core::us_to_s(now_mono - session_.disconnected_since_mono_us()), why, next));
  } else if (scan_age_s < 0 || scan_age_s > 3.0 * period_s) {
    health_.set_level(ssm::health_t::LEVEL_ERROR,
                      scan_age_s < 0 ? "connected to " + where_ + ", no scan yet"
                                     : fmt::format("connected to {}, no scan for {:.2f} s", where_, scan_age_s));
  } else if (sc.malformed > malformed_at_last_publish_) {
    health_.set_level(ssm::health_t::LEVEL_WARN,
                      fmt::format("streaming from {}; {} malformed telegrams skipped", where_, sc.malformed));
  } else {
    health_.set_level(ssm::health_t::LEVEL_OK, "streaming from " + where_);
  }
  if (health_.maybe_publish(clock_.now_utime(), now_mono)) malformed_at_last_publish_ = sc.malformed;
}

void DriverApp::stop() {
  if (session_.streaming() && conn_.send(session_.stop_request()).ok()) conn_.drain(100);
  conn_.close();
}

core::DeviceProfile find_device(const std::string& value, const std::vector<std::filesystem::path>& dirs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (value.ends_with(".yaml")) {
    if (!fs::is_regular_file(value, ec)) throw std::runtime_error("--device " + value + ": no such file");
    return core::load_device_profile(value);
  }
  const bool bare = !value.empty() && value.find('/') == std::string::npos;
  std::string looked;
  std::set<std::string> known;
  for (const auto& dir : dirs) {
    if (bare && fs::is_regular_file(dir / (value + ".yaml"), ec)) return core::load_device_profile(dir / (value + ".yaml"));
    looked += (looked.empty() ? "" : ", ") + dir.string();
    for (auto& name : core::device_profile_names(dir)) known.insert(std::move(name));
  }
  std::string names;
  for (const auto& n : known) names += (names.empty() ? "" : ", ") + n;
  throw std::runtime_error("--device " + value + ": no such profile in " + (looked.empty() ? "(no directory)" : looked) +
                           "; known: " + (names.empty() ? "none" : names) + " (or give a profile's .yaml path)");
}

std::vector<std::filesystem::path> default_device_dirs(const std::filesystem::path& executable) {
  std::vector<std::filesystem::path> dirs{"config/devices"};
  if (executable.has_parent_path())
    dirs.push_back((executable.parent_path() / ".." / ".." / "config" / "devices").lexically_normal());
  return dirs;
}

}  // namespace ssm::scanner_driver
