// The simulated scanner over real loopback TCP: it streams after
// `sEN LMDscandata 1`, and an unplugged cable closes the port (the client sees
// EOF, a new connection is refused) until it is plugged back in.
#include "scanner_server.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <string>

#include "ssm/common/tcp.hpp"
#include "ssm/core/devices/cola_a.hpp"
#include "ssm/core/devices/cola_a_link.hpp"
#include "tcp_test_client.hpp"

namespace ssm::sim {
namespace {

int test_port() { return 47000 + static_cast<int>(::getpid() % 2000); }

core::ScannerConfig scanner(int port) {
  core::ScannerConfig s;
  s.id = "left";
  s.fov_rad = core::deg_to_rad(270);
  s.resolution_rad = core::deg_to_rad(0.25);
  s.rate_hz = 25;
  s.range_max_m = 20;
  s.port = port;
  return s;
}

using test::connect_to;

// What arrives on c within timeout_ms ("" on EOF or nothing).
std::string read_some(common::TcpConnection& c, int timeout_ms, bool* eof = nullptr) {
  pollfd p{c.fd(), POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return {};
  std::string got;
  const bool closed = c.read_available(got).closed();
  if (eof) *eof = closed;
  return got;
}

// Lets the server accept and read what the client sent.
void service_for(ScannerServer& s, int rounds = 20) {
  for (int i = 0; i < rounds; ++i) {
    s.service();
    ::usleep(1000);
  }
}

// The server's only client, which has asked for scans and read the answer.
common::TcpConnection streaming_client(ScannerServer& server, int port) {
  common::TcpStatus st;
  common::TcpConnection c = connect_to(port, &st);
  EXPECT_TRUE(st.ok()) << st.error;
  service_for(server);
  EXPECT_EQ(server.client_count(), 1u);
  EXPECT_TRUE(c.send("\x02sEN LMDscandata 1\x03").ok());
  EXPECT_TRUE(c.drain(500).ok());
  service_for(server);
  EXPECT_EQ(read_some(c, 500), "\x02sEA LMDscandata 1\x03");
  return c;
}

TEST(ScannerServer, StreamsAfterEnableAndUnplugClosesThePortUntilPluggedBackIn) {
  const int port = test_port();
  ScannerServer server(scanner(port), "127.0.0.1", 1, 0.0, 0.0);
  const auto empty_scene = [](double) { return core::Scene{}; };
  common::TcpConnection c = streaming_client(server, port);
  ASSERT_TRUE(c.connected());
  server.update(0.0, empty_scene);   // the scan at t = 0, latency 0: sent now
  const std::string telegram = read_some(c, 500);
  EXPECT_EQ(telegram.rfind("\x02sSN LMDscandata", 0), 0u) << telegram.substr(0, 30);

  server.set_plugged_in(false);
  EXPECT_FALSE(server.plugged_in());
  EXPECT_EQ(server.client_count(), 0u);
  EXPECT_EQ(server.stats().unplugs, 1u);
  bool eof = false;
  for (int i = 0; i < 50 && !eof; ++i) read_some(c, 100, &eof);   // drain, then EOF
  EXPECT_TRUE(eof) << "the client did not see its connection close";
  common::TcpStatus st;
  connect_to(port, &st);
  EXPECT_EQ(st.error, "127.0.0.1:" + std::to_string(port) + ": connect: Connection refused");
  server.update(0.04, empty_scene);   // measured while unplugged: lost, no crash
  service_for(server, 2);

  server.set_plugged_in(true);
  EXPECT_TRUE(server.plugged_in());
  c = connect_to(port, &st);
  ASSERT_TRUE(st.ok()) << "connect after replug: " << st.error;
  service_for(server);
  EXPECT_EQ(server.client_count(), 1u);
}

TEST(ScannerServer, MeasuresAheadAndSendsAtTheScanInstantPlusLatency) {
  const int port = test_port() + 1;
  core::ScannerConfig cfg = scanner(port);   // 25 Hz: scans at 0, 0.04, 0.08 s
  cfg.latency_s = 0.0;
  ScannerServer server(cfg, "127.0.0.1", 1, 0.0, 0.0);
  const auto empty_scene = [](double) { return core::Scene{}; };
  common::TcpConnection c = streaming_client(server, port);
  server.update(0.0, empty_scene);
  EXPECT_EQ(server.stats().telegrams_sent, 1u);
  EXPECT_NE(read_some(c, 500), "");

  // The next scan (0.04 s) is computed kMeasureAheadS = 5 ms before its instant...
  server.update(0.034, empty_scene);
  EXPECT_EQ(server.stats().scans_measured, 1u);
  EXPECT_NEAR(server.next_event_s(), 0.035, 1e-12);
  server.update(0.036, empty_scene);
  EXPECT_EQ(server.stats().scans_measured, 2u);
  EXPECT_EQ(server.stats().telegrams_sent, 1u);   // ...held until it is due
  EXPECT_NEAR(server.next_event_s(), 0.04, 1e-12);
  EXPECT_EQ(read_some(c, 50), "");
  // ...and sent at its instant (latency 0) without being computed then.
  server.send_due(0.04);
  EXPECT_EQ(server.stats().telegrams_sent, 2u);
  EXPECT_EQ(server.stats().scans_measured, 2u);
  EXPECT_EQ(read_some(c, 500).rfind("\x02sSN LMDscandata", 0), 0u);
}

// A client that asks for scans and then stops reading fills the kernel's
// buffers, then its 4 MiB queue: it is dropped, and the server never blocks.
TEST(ScannerServer, AClientThatStopsReadingIsDroppedNotWaitedFor) {
  const int port = test_port() + 2;
  core::ScannerConfig cfg = scanner(port);
  ScannerServer server(cfg, "127.0.0.1", 1, 0.0, 0.0);
  const auto empty_scene = [](double) { return core::Scene{}; };
  common::TcpConnection c = streaming_client(server, port);
  ASSERT_EQ(server.client_count(), 1u);
  auto emulator = core::make_cola_a_emulator(server.geometry());
  emulator->on_bytes(core::cola::frame("sEN LMDscandata 1"));
  const std::size_t telegram_bytes = emulator->scan_bytes(server.measure(0.0, core::Scene{})).size();
  // Never more than queue + kernel buffers (a few MiB on loopback) of telegrams.
  const auto most = static_cast<int>((ScannerServer::kMaxQueuedBytes + (64u << 20)) / telegram_bytes);
  double t = 0.0;
  for (int i = 0; i < most && server.client_count() == 1; ++i, t += 0.04) server.update(t, empty_scene);
  EXPECT_EQ(server.client_count(), 0u);
  EXPECT_EQ(server.stats().clients_dropped, 1u);
}

}  // namespace
}  // namespace ssm::sim
