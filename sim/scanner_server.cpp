#include "scanner_server.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace ssm::sim {

ScannerServer::ScannerServer(const core::ScannerConfig& cfg, const std::string& bind_address, std::uint64_t seed,
                             double first_scan_s, double drift_ppm)
    : cfg_(cfg),
      geometry_{cfg.angle_min_rad(), cfg.resolution_rad, cfg.beam_count(), cfg.rate_hz, cfg.range_min_m,
                cfg.range_max_m, 0x51A000u + static_cast<std::uint32_t>(cfg.port)},
      bind_address_(bind_address),
      rng_(seed),
      period_s_(1.0 / cfg.rate_hz),
      next_scan_s_(first_scan_s),
      drift_(drift_ppm * 1e-6) {
  if (const auto st = listener_.listen(bind_address, cfg.port); !st.ok()) throw std::runtime_error(st.error);
  // A protocol without an emulation fails here, at start-up.
  (void)core::make_scanner_emulator(cfg.protocol, geometry_);
  spdlog::info("scanner '{}' serving {} on {}:{} ({} beams, {} Hz, latency {} s)", cfg.id, core::to_string(cfg.protocol),
               bind_address, cfg.port, cfg.beam_count(), cfg.rate_hz, cfg.latency_s);
}

std::uint64_t ScannerServer::device_us(double t_s) const {
  // Time since the device started (with the sim), on the device's own (drifting) clock; the emulator wraps it.
  return static_cast<std::uint64_t>(std::llround(std::max(0.0, t_s) * (1.0 + drift_) * 1e6));
}

core::EmulatedScan ScannerServer::measure(double t_s, const core::Scene& scene) {
  const int n = cfg_.beam_count();
  core::BeamFan fan{cfg_.pose, cfg_.angle_min_rad(), cfg_.resolution_rad, n, cfg_.range_max_m};
  core::EmulatedScan s;
  s.ranges_m = core::raycast(fan, scene);
  core::apply_sensor_noise(s.ranges_m, cfg_.noise_m, cfg_.dropout_prob, cfg_.range_min_m, cfg_.range_max_m, rng_);
  s.counter = counter_++;
  s.device_scan_us = device_us(t_s);
  s.device_transmission_us = device_us(t_s + cfg_.latency_s);
  s.intensities.reserve(s.ranges_m.size());
  // Remission falls with range; 0 without echo.
  for (const double r : s.ranges_m)
    s.intensities.push_back(r > 0.0 ? static_cast<float>(std::lround(std::clamp(255.0 - 8.0 * r, 20.0, 255.0))) : 0.0f);
  return s;
}

void ScannerServer::update(double t_s, const std::function<core::Scene(double)>& scene_at) {
  while (next_scan_s_ <= t_s + kMeasureAheadS) {
    pending_.push_back({next_scan_s_ + cfg_.latency_s, measure(next_scan_s_, scene_at(next_scan_s_))});
    ++stats_.scans_measured;
    next_scan_s_ += period_s_;
  }
  send_due(t_s);   // a scan measured late (the simulator was held up) leaves at once
}

void ScannerServer::send_due(double t_s) {
  while (!pending_.empty() && pending_.front().send_s <= t_s) {
    send_late_max_s_ = std::max(send_late_max_s_, t_s - pending_.front().send_s);
    for (auto& c : clients_) {  // none while unplugged: the scan is lost
      const std::string bytes = c.emulator->scan_bytes(pending_.front().scan);  // empty: not streaming
      if (bytes.empty()) continue;
      send_to(c, bytes);
      ++stats_.telegrams_sent;
    }
    pending_.pop_front();
  }
  for (auto& c : clients_) c.conn.flush();   // also what an earlier send left (POLLOUT); closes on error
  const auto before = clients_.size();
  std::erase_if(clients_, [](const Client& c) { return !c.conn.is_open(); });
  if (clients_.size() != before) {
    stats_.clients_dropped += before - clients_.size();
    spdlog::info("scanner '{}': client gone ({} left)", cfg_.id, clients_.size());
  }
}

void ScannerServer::send_to(Client& c, std::string_view bytes) {
  // Too far behind (the queue is full): dropped, as a device would drop it.
  if (c.conn.send(bytes).code == common::TcpStatus::Code::kFull) c.conn.close();
}

void ScannerServer::set_plugged_in(bool plugged_in) {
  if (plugged_in == this->plugged_in()) return;
  if (plugged_in) {
    if (const auto st = listener_.listen(bind_address_, cfg_.port); st.ok())
      spdlog::warn("scanner '{}': plugged back in, listening on {}:{}", cfg_.id, bind_address_, cfg_.port);
    else  // e.g. the port taken meanwhile: stay unplugged, retry
      spdlog::error("scanner '{}': cannot listen again: {}", cfg_.id, st.error);
    return;
  }
  listener_.close();
  stats_.clients_dropped += clients_.size();
  clients_.clear();   // closing each connection
  ++stats_.unplugs;
  spdlog::warn("scanner '{}': unplugged (port {} closed)", cfg_.id, cfg_.port);
}

void ScannerServer::service() {
  if (!plugged_in()) return;
  for (common::TcpConnection conn; listener_.accept(conn, {kMaxQueuedBytes, false}).ok();) {
    clients_.push_back({std::move(conn), core::make_scanner_emulator(cfg_.protocol, geometry_)});
    ++stats_.clients_accepted;
    spdlog::info("scanner '{}': client connected ({} now)", cfg_.id, clients_.size());
  }
  std::string data;
  for (auto& c : clients_) {
    data.clear();
    c.conn.read_available(data);   // a close shows as !is_open(): dropped in send_due
    if (data.empty()) continue;
    const std::uint64_t bad_before = c.emulator->bad_requests();
    const std::string answer = c.emulator->on_bytes(data);
    if (c.emulator->bad_requests() > bad_before) {
      stats_.bad_requests += c.emulator->bad_requests() - bad_before;
      spdlog::warn("scanner '{}': unsupported request ({} so far)", cfg_.id, stats_.bad_requests);
    }
    if (!answer.empty()) send_to(c, answer);
  }
}

void ScannerServer::add_poll_fds(std::vector<pollfd>& fds) const {
  if (plugged_in()) fds.push_back({listener_.fd(), listener_.poll_events(), 0});
  for (const auto& c : clients_)
    if (c.conn.is_open()) fds.push_back({c.conn.fd(), c.conn.poll_events(), 0});
}

double ScannerServer::next_send_s() const {
  return pending_.empty() ? std::numeric_limits<double>::infinity() : pending_.front().send_s;
}

double ScannerServer::take_send_late_max_s() { return std::exchange(send_late_max_s_, 0.0); }

double ScannerServer::next_event_s() const {
  double next = next_scan_s_ - kMeasureAheadS;
  if (!pending_.empty()) next = std::min(next, pending_.front().send_s);
  return next;
}

}  // namespace ssm::sim
