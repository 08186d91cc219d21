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

namespace cola = core::cola;

ScannerServer::ScannerServer(const core::ScannerConfig& cfg, const std::string& bind_address, std::uint64_t seed,
                             double first_scan_s, double drift_ppm)
    : cfg_(cfg),
      bind_address_(bind_address),
      rng_(seed),
      period_s_(1.0 / cfg.rate_hz),
      next_scan_s_(first_scan_s),
      drift_(drift_ppm * 1e-6) {
  if (const auto st = listener_.listen(bind_address, cfg.port); !st.ok()) throw std::runtime_error(st.error);
  spdlog::info("scanner '{}' serving CoLa-A on {}:{} ({} beams, {} Hz, latency {} s)", cfg.id, bind_address,
               cfg.port, cfg.beam_count(), cfg.rate_hz, cfg.latency_s);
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
        send_to(c, pending_.front().bytes);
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
    clients_.push_back({std::move(conn), {}, false});
    ++stats_.clients_accepted;
    spdlog::info("scanner '{}': client connected ({} now)", cfg_.id, clients_.size());
  }
  std::string data;
  for (auto& c : clients_) {
    data.clear();
    c.conn.read_available(data);   // a close shows as !is_open(): dropped in send_due
    c.framer.feed(data);
    while (const auto body = c.framer.next()) {
      if (*body == "sEN LMDscandata 1") {
        c.streaming = true;
        send_to(c, cola::frame("sEA LMDscandata 1"));
      } else if (*body == "sEN LMDscandata 0") {
        c.streaming = false;
        send_to(c, cola::frame("sEA LMDscandata 0"));
      } else {
        ++stats_.bad_requests;
        spdlog::warn("scanner '{}': unsupported request '{}'", cfg_.id, body->substr(0, 40));
        send_to(c, cola::frame("sFA 1"));
      }
    }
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
