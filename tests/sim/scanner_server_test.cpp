// The simulated scanner over real loopback TCP: it streams after
// `sEN LMDscandata 1`, and an unplugged cable closes the port (the client sees
// EOF, a new connection is refused) until it is plugged back in.
#include "scanner_server.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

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

// A blocking client socket connected to 127.0.0.1:port, or -1 with errno set.
int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    return -1;
  }
  return fd;
}

// What arrives on fd within timeout_ms ("" on EOF or nothing).
std::string read_some(int fd, int timeout_ms, bool* eof = nullptr) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return {};
  char buf[65536];
  const ssize_t n = ::read(fd, buf, sizeof buf);
  if (eof) *eof = n == 0;
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string{};
}

// Lets the server accept and read what the client sent.
void service_for(ScannerServer& s, int rounds = 20) {
  for (int i = 0; i < rounds; ++i) {
    s.service();
    ::usleep(1000);
  }
}

TEST(ScannerServer, StreamsAfterEnableAndUnplugClosesThePortUntilPluggedBackIn) {
  const int port = test_port();
  ScannerServer server(scanner(port), "127.0.0.1", 1, 0.0, 0.0);
  const auto empty_scene = [](double) { return core::Scene{}; };
  int c = connect_to(port);
  ASSERT_GE(c, 0) << "connect: " << std::strerror(errno);
  service_for(server);
  ASSERT_EQ(server.client_count(), 1u);
  const std::string enable = "\x02sEN LMDscandata 1\x03";
  ASSERT_EQ(::write(c, enable.data(), enable.size()), static_cast<ssize_t>(enable.size()));
  service_for(server);
  EXPECT_EQ(read_some(c, 500), "\x02sEA LMDscandata 1\x03");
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
  ::close(c);
  EXPECT_EQ(connect_to(port), -1);
  EXPECT_EQ(errno, ECONNREFUSED);
  server.update(0.04, empty_scene);   // measured while unplugged: lost, no crash
  service_for(server, 2);

  server.set_plugged_in(true);
  EXPECT_TRUE(server.plugged_in());
  c = connect_to(port);
  ASSERT_GE(c, 0) << "connect after replug: " << std::strerror(errno);
  service_for(server);
  EXPECT_EQ(server.client_count(), 1u);
  ::close(c);
}

TEST(ScannerServer, MeasuresAheadAndSendsAtTheScanInstantPlusLatency) {
  const int port = test_port() + 1;
  core::ScannerConfig cfg = scanner(port);   // 25 Hz: scans at 0, 0.04, 0.08 s
  cfg.latency_s = 0.0;
  ScannerServer server(cfg, "127.0.0.1", 1, 0.0, 0.0);
  const auto empty_scene = [](double) { return core::Scene{}; };
  const int c = connect_to(port);
  ASSERT_GE(c, 0) << "connect: " << std::strerror(errno);
  service_for(server);
  const std::string enable = "\x02sEN LMDscandata 1\x03";
  ASSERT_EQ(::write(c, enable.data(), enable.size()), static_cast<ssize_t>(enable.size()));
  service_for(server);
  EXPECT_EQ(read_some(c, 500), "\x02sEA LMDscandata 1\x03");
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
  ::close(c);
}

}  // namespace
}  // namespace ssm::sim
