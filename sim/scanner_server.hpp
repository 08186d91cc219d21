#pragma once
// One simulated scanner: measures scans on its schedule (ray-cast through
// core::raycast, with noise and dropouts), holds each scan back latency_s,
// then sends it to every client that asked for scans, in the protocol the
// cell gives the scanner (CoLa-A, CoLa-B or SCIP 2.0: a core::ScannerEmulator
// per client answers its requests and encodes its scans).
//
// A scan is measured up to kMeasureAheadS before its scan instant (the
// world at that instant is known: the scenario's people follow fixed
// trajectories), so the ~0.2 ms of ray casting does not delay it: it leaves
// at scan instant + latency_s, a device's fixed latency, and the
// simulator's own cost does not show as scanner (or driver) latency.
#include <poll.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ssm/core/cell/cell_config.hpp"
#include "ssm/core/devices/scanner_emulator.hpp"
#include "ssm/common/tcp.hpp"
#include "ssm/core/sim/scan_raycast.hpp"

namespace ssm::sim {

struct ScannerStats {
  std::uint64_t scans_measured = 0;
  std::uint64_t telegrams_sent = 0;
  std::uint64_t clients_accepted = 0;
  std::uint64_t clients_dropped = 0;
  std::uint64_t bad_requests = 0;
  std::uint64_t unplugs = 0;
};

class ScannerServer {
 public:
  // first_scan_s staggers scanners; drift_ppm makes the device clock run fast (+) or slow.
  ScannerServer(const core::ScannerConfig& cfg, const std::string& bind_address, std::uint64_t seed,
                double first_scan_s, double drift_ppm);

  static constexpr double kMeasureAheadS = 0.005;
  // A client further behind than this is dropped: a stalled client never stalls the world.
  static constexpr std::size_t kMaxQueuedBytes = 4 * 1024 * 1024;

  // Measures every scan due by t_s + kMeasureAheadS (scene_at(t) gives the
  // world at time t), then sends every telegram whose send time has come.
  void update(double t_s, const std::function<core::Scene(double)>& scene_at);
  // Sends every telegram whose send time has come. The sim calls it first
  // after waking, so that a due telegram never waits for a ray cast.
  void send_due(double t_s);
  // Accepts connections and reads requests; call when poll() wakes up.
  void service();
  void add_poll_fds(std::vector<pollfd>& fds) const;
  double next_event_s() const;
  // Send time of the next telegram waiting to leave; +inf when none.
  double next_send_s() const;
  // Largest lateness of a sent telegram (sent time - due time) since the last
  // call, s: the simulated device's own jitter, which bench/e2e counts as
  // driver latency.
  double take_send_late_max_s();
  // A pulled cable: the port closes (clients dropped, connections refused) and
  // telegrams are lost; plugging back in listens again. The device keeps
  // measuring (its counter and clock run on).
  void set_plugged_in(bool plugged_in);
  bool plugged_in() const { return listener_.listening(); }

  const core::ScannerConfig& config() const { return cfg_; }
  const ScannerStats& stats() const { return stats_; }
  std::size_t client_count() const { return clients_.size(); }
  // The scan measured at t_s (exposed for benchmarks and tests).
  core::EmulatedScan measure(double t_s, const core::Scene& scene);
  const core::EmulatedGeometry& geometry() const { return geometry_; }

 private:
  struct Client {
    common::TcpConnection conn;
    std::unique_ptr<core::ScannerEmulator> emulator;
  };
  struct Pending {
    double send_s;
    core::EmulatedScan scan;
  };

  std::uint64_t device_us(double t_s) const;
  void send_to(Client& c, std::string_view bytes);

  core::ScannerConfig cfg_;
  core::EmulatedGeometry geometry_;
  std::string bind_address_;
  common::TcpListener listener_;
  std::mt19937_64 rng_;
  double period_s_;
  double next_scan_s_;
  double drift_;
  std::uint32_t counter_ = 0;
  std::deque<Pending> pending_;
  std::vector<Client> clients_;
  ScannerStats stats_;
  double send_late_max_s_ = 0.0;
};

}  // namespace ssm::sim
