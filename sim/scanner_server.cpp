#include "scanner_server.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace ssm::sim {

namespace cola = core::cola;

ScannerServer::ScannerServer(const core::ScannerConfig& cfg, const std::string& bind_address, std::uint64_t seed,
                             double first_scan_s, double drift_ppm)
    : cfg_(cfg),
      bind_address_(bind_address),
      rng_(seed),
      period_s_(1.0 / cfg.rate_hz),
      next_scan_s_(first_scan_s),
      drift_(drift_ppm * 1e-6) {
  listen_fd_ = listen_tcp(bind_address, cfg.port);
  spdlog::info("scanner '{}' serving CoLa-A on {}:{} ({} beams, {} Hz, latency {} s)", cfg.id, bind_address,
               cfg.port, cfg.beam_count(), cfg.rate_hz, cfg.latency_s);
}

ScannerServer::~ScannerServer() {
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

std::uint32_t ScannerServer::device_us(double t_s) const {
  // Time since the device started (with the sim), on the device's own (drifting) clock.
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(t_s * (1.0 + drift_) * 1e6)));
}

std::string ScannerServer::make_telegram(double t_s, const core::Scene& scene) {
  const int n = cfg_.beam_count();
  core::BeamFan fan{cfg_.pose, cfg_.angle_min_rad(), cfg_.resolution_rad, n, cfg_.range_max_m};
  std::vector<double> ranges = core::raycast(fan, scene);
  core::apply_sensor_noise(ranges, cfg_.noise_m, cfg_.dropout_prob, cfg_.range_min_m, cfg_.range_max_m, rng_);

  cola::ScanTelegram t;
  t.serial = 0x51A000u + static_cast<std::uint32_t>(cfg_.port);
  t.telegram_counter = counter_;
  t.scan_counter = counter_;
  t.time_since_startup_us = device_us(t_s);
  t.time_of_transmission_us = device_us(t_s + cfg_.latency_s);
  t.scan_frequency = static_cast<std::uint32_t>(std::lround(cfg_.rate_hz * 100.0));
  t.measurement_frequency = static_cast<std::uint32_t>(std::lround(cfg_.rate_hz * 2.0 * std::numbers::pi / cfg_.resolution_rad / 100.0));
  const std::int32_t start = cola::cola_angle_from_frame_rad(cfg_.angle_min_rad());
  const auto step = static_cast<std::uint32_t>(std::lround(cfg_.resolution_rad * 180.0 / std::numbers::pi * 1e4));
  cola::Channel dist{"DIST1", 1.0f, 0.0f, start, step, {}};
  cola::Channel rssi{"RSSI1", 1.0f, 0.0f, start, step, {}};
  dist.values.reserve(ranges.size());
  rssi.values.reserve(ranges.size());
  for (const double r : ranges) {
    const long mm = std::lround(r * 1000.0);
    dist.values.push_back(static_cast<std::uint32_t>(std::clamp(mm, 0L, 65535L)));
    // Remission falls with range; 0 without echo.
    rssi.values.push_back(mm > 0 ? static_cast<std::uint32_t>(std::clamp(255.0 - 8.0 * r, 20.0, 255.0)) : 0u);
  }
  t.channels16.push_back(std::move(dist));
  t.channels16.push_back(std::move(rssi));
  ++counter_;
  return cola::format_telegram(t);
}

void ScannerServer::update(double t_s, const std::function<core::Scene(double)>& scene_at) {
  while (next_scan_s_ <= t_s + kMeasureAheadS) {
    pending_.push_back({next_scan_s_ + cfg_.latency_s, make_telegram(next_scan_s_, scene_at(next_scan_s_))});
    ++stats_.scans_measured;
    next_scan_s_ += period_s_;
  }
  send_due(t_s);   // a scan measured late (the simulator was held up) leaves at once
}

void ScannerServer::send_due(double t_s) {
  while (!pending_.empty() && pending_.front().send_s <= t_s) {
    send_late_max_s_ = std::max(send_late_max_s_, t_s - pending_.front().send_s);
    for (auto& c : clients_)   // none while unplugged: the telegram is lost
      if (c.streaming) {
        c.peer->send(pending_.front().bytes);
        ++stats_.telegrams_sent;
      }
    pending_.pop_front();
  }
  for (auto& c : clients_) c.peer->flush();   // also what an earlier send left (POLLOUT)
  const auto before = clients_.size();
  std::erase_if(clients_, [](const Client& c) { return !c.peer->open(); });
  if (clients_.size() != before) {
    stats_.clients_dropped += before - clients_.size();
    spdlog::info("scanner '{}': client gone ({} left)", cfg_.id, clients_.size());
  }
}

void ScannerServer::set_plugged_in(bool plugged_in) {
  if (plugged_in == this->plugged_in()) return;
  if (plugged_in) {
    try {
      listen_fd_ = listen_tcp(bind_address_, cfg_.port);
      spdlog::warn("scanner '{}': plugged back in, listening on {}:{}", cfg_.id, bind_address_, cfg_.port);
    } catch (const std::exception& e) {   // e.g. the port taken meanwhile: stay unplugged, retry
      spdlog::error("scanner '{}': cannot listen again: {}", cfg_.id, e.what());
    }
    return;
  }
  ::close(listen_fd_);
  listen_fd_ = -1;
  stats_.clients_dropped += clients_.size();
  clients_.clear();   // Peer's destructor closes the connection
  ++stats_.unplugs;
  spdlog::warn("scanner '{}': unplugged (port {} closed)", cfg_.id, cfg_.port);
}

void ScannerServer::service() {
  if (listen_fd_ < 0) return;
  for (int fd; (fd = accept_peer(listen_fd_)) >= 0;) {
    clients_.push_back({std::make_unique<Peer>(fd), {}, false});
    ++stats_.clients_accepted;
    spdlog::info("scanner '{}': client connected ({} now)", cfg_.id, clients_.size());
  }
  for (auto& c : clients_) {
    const auto data = c.peer->read_available();
    if (!data) continue;
    c.framer.feed(*data);
    while (const auto body = c.framer.next()) {
      if (*body == "sEN LMDscandata 1") {
        c.streaming = true;
        c.peer->send(cola::frame("sEA LMDscandata 1"));
      } else if (*body == "sEN LMDscandata 0") {
        c.streaming = false;
        c.peer->send(cola::frame("sEA LMDscandata 0"));
      } else {
        ++stats_.bad_requests;
        spdlog::warn("scanner '{}': unsupported request '{}'", cfg_.id, body->substr(0, 40));
        c.peer->send(cola::frame("sFA 1"));
      }
    }
  }
}

void ScannerServer::add_poll_fds(std::vector<pollfd>& fds) const {
  if (listen_fd_ >= 0) fds.push_back({listen_fd_, POLLIN, 0});
  for (const auto& c : clients_)
    if (c.peer->open())
      fds.push_back({c.peer->fd(), static_cast<short>(POLLIN | (c.peer->wants_write() ? POLLOUT : 0)), 0});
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
