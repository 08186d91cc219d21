// The TCP layer over real loopback TCP: connect (success, refused, timed out
// against a full backlog), a bounded output queue with partial writes, peer
// close, several clients on one listener, and the error convention.
#include "ssm/common/tcp.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <string>
#include <vector>

#include "ssm/common/clock.hpp"

namespace ssm::common {
namespace {

using Code = TcpStatus::Code;

core::TimeUs now_us() { return SystemClock{}.now_mono(); }

// Waits up to timeout_ms for `events` on fd; the revents.
short wait_for(int fd, short events, int timeout_ms = 1000) {
  pollfd p{fd, events, 0};
  return ::poll(&p, 1, timeout_ms) > 0 ? p.revents : 0;
}

TcpListener listen_loopback(int backlog = 8) {
  TcpListener l;
  const TcpStatus s = l.listen("127.0.0.1", 0, backlog);
  EXPECT_TRUE(s.ok()) << s.error;
  return l;
}

// A client connected to 127.0.0.1:port (the handshake completed).
TcpConnection connect_to(int port, TcpOptions options = {}) {
  TcpConnection c(options);
  TcpStatus s = c.connect("127.0.0.1", port, now_us(), 1'000'000);
  for (int i = 0; i < 100 && s.code == Code::kPending; ++i) {
    wait_for(c.fd(), c.poll_events(), 10);
    s = c.update_connect(now_us());
  }
  EXPECT_TRUE(s.ok()) << s.error;
  return c;
}

TcpConnection accept_one(TcpListener& l) {
  TcpConnection c;
  EXPECT_NE(wait_for(l.fd(), l.poll_events()) & POLLIN, 0) << "nothing to accept";
  const TcpStatus s = l.accept(c);
  EXPECT_TRUE(s.ok()) << s.error;
  return c;
}

int local_port(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

// Reads from c until `n` bytes came (or 1 s of nothing); what arrived.
std::string read_n(TcpConnection& c, std::size_t n) {
  std::string got;
  while (got.size() < n && (wait_for(c.fd(), POLLIN) & POLLIN)) {
    if (c.read_available(got).closed()) break;
  }
  return got;
}

TEST(Tcp, ConnectsAndBytesFlowBothWays) {
  TcpListener l = listen_loopback();
  ASSERT_GT(l.port(), 0);
  EXPECT_EQ(l.endpoint(), "127.0.0.1:" + std::to_string(l.port()));
  TcpConnection client = connect_to(l.port());
  ASSERT_TRUE(client.connected());
  EXPECT_EQ(client.endpoint(), "127.0.0.1:" + std::to_string(l.port()));
  EXPECT_EQ(client.poll_events(), POLLIN);  // nothing queued
  TcpConnection server = accept_one(l);
  ASSERT_TRUE(server.connected());
  // The accepted side is named by the peer's numeric address.
  EXPECT_EQ(server.endpoint(), "127.0.0.1:" + std::to_string(local_port(client.fd())));

  ASSERT_TRUE(client.send("hello").ok());
  EXPECT_EQ(read_n(server, 5), "hello");
  ASSERT_TRUE(server.send("world!").ok());
  EXPECT_EQ(read_n(client, 6), "world!");
  // Nothing more there: kOk and nothing appended.
  std::string none;
  EXPECT_TRUE(client.read_available(none).ok());
  EXPECT_EQ(none, "");
}

TEST(Tcp, ConnectRefusedNamesTheEndpointAndTheErrnoText) {
  int port = 0;
  {
    TcpListener gone = listen_loopback();
    port = gone.port();
  }  // closed: nothing listens on the port now
  TcpConnection c;
  TcpStatus s = c.connect("127.0.0.1", port, now_us(), 1'000'000);
  if (s.code == Code::kPending) {
    wait_for(c.fd(), c.poll_events());
    s = c.update_connect(now_us());
  }
  EXPECT_EQ(s.code, Code::kClosed);
  EXPECT_EQ(s.error, "127.0.0.1:" + std::to_string(port) + ": connect: Connection refused");
  EXPECT_EQ(c.fd(), -1);
  EXPECT_EQ(c.state(), TcpConnection::State::kClosed);
  EXPECT_EQ(c.poll_events(), 0);
}

// A listener with backlog 0 that never accepts holds one connection; the
// kernel drops the next SYN, so that connect stays in progress until its
// deadline (on the caller's clock: the test passes the time).
TEST(Tcp, ConnectTimesOutAtItsDeadline) {
  TcpListener l = listen_loopback(0);
  TcpConnection filler = connect_to(l.port());
  ASSERT_TRUE(filler.connected());
  TcpConnection c;
  const core::TimeUs t0 = now_us();
  ASSERT_EQ(c.connect("127.0.0.1", l.port(), t0, 50'000).code, Code::kPending);
  EXPECT_EQ(c.poll_events(), POLLOUT);
  EXPECT_EQ(wait_for(c.fd(), POLLOUT, 50), 0) << "the connection was accepted: the backlog is not full";
  EXPECT_EQ(c.update_connect(t0 + 49'999).code, Code::kPending);
  const TcpStatus s = c.update_connect(t0 + 50'000);
  EXPECT_EQ(s.code, Code::kClosed);
  EXPECT_EQ(s.error, "127.0.0.1:" + std::to_string(l.port()) + ": connect timed out after 50 ms");
  EXPECT_EQ(c.fd(), -1);
}

TEST(Tcp, BytesSentWhileConnectingLeaveOnceConnected) {
  TcpListener l = listen_loopback();
  TcpConnection c;
  TcpStatus s = c.connect("127.0.0.1", l.port(), now_us(), 1'000'000);
  ASSERT_NE(s.code, Code::kClosed) << s.error;
  ASSERT_TRUE(c.send("early").ok());
  for (int i = 0; i < 100 && s.code == Code::kPending; ++i) {
    wait_for(c.fd(), c.poll_events(), 10);
    s = c.update_connect(now_us());
  }
  ASSERT_TRUE(s.ok()) << s.error;
  TcpConnection server = accept_one(l);
  EXPECT_EQ(read_n(server, 5), "early");
}

TEST(Tcp, PeerCloseIsReportedAfterItsLastBytes) {
  TcpListener l = listen_loopback();
  TcpConnection client = connect_to(l.port());
  TcpConnection server = accept_one(l);
  ASSERT_TRUE(server.send("bye").ok());
  ASSERT_TRUE(server.drain(1000).ok());
  server.close();

  std::string got;
  TcpStatus s;
  for (int i = 0; i < 10 && !s.closed(); ++i) {
    wait_for(client.fd(), POLLIN);
    s = client.read_available(got);
  }
  EXPECT_EQ(got, "bye");
  EXPECT_EQ(s.code, Code::kClosed);
  EXPECT_EQ(s.error, "127.0.0.1:" + std::to_string(l.port()) + ": closed by the peer");
  EXPECT_FALSE(client.is_open());
  const TcpStatus after = client.send("x");
  EXPECT_EQ(after.code, Code::kClosed);
  EXPECT_EQ(after.error, "127.0.0.1:" + std::to_string(l.port()) + ": not connected");
}

// The peer does not read: the kernel's buffers fill, then the queue, then a
// send that does not fit is refused whole (counted; the connection stays
// open), while one that fits exactly is taken. When the peer reads, every
// byte taken arrives, in order.
TEST(Tcp, TheOutputQueueIsBoundedAndPartialWritesKeepTheOrder) {
  constexpr std::size_t kBound = 64 * 1024, kChunk = 10'000;
  TcpListener l = listen_loopback();
  TcpConnection client = connect_to(l.port(), TcpOptions{kBound, false});
  TcpConnection server = accept_one(l);
  ASSERT_EQ(client.max_queued_bytes(), kBound);

  std::string sent;  // every byte a send() took
  auto chunk = [&](std::size_t n) {
    std::string c(n, '\0');
    for (std::size_t i = 0; i < n; ++i) c[i] = static_cast<char>('a' + (sent.size() + i) % 26);
    return c;
  };
  TcpStatus s;
  for (int i = 0; i < 100'000; ++i) {  // loopback buffers hold a few MiB: far fewer turns
    const std::string c = chunk(kChunk);
    s = client.send(c);
    if (!s.ok()) break;
    sent += c;
    EXPECT_LE(client.queued_bytes(), kBound);
  }
  ASSERT_EQ(s.code, Code::kFull) << s.error;
  const std::size_t queued = client.queued_bytes();
  EXPECT_GT(queued + kChunk, kBound);  // that is why it was refused
  EXPECT_LE(queued, kBound);
  EXPECT_EQ(client.refused_sends(), 1u);
  EXPECT_TRUE(client.connected());
  EXPECT_EQ(client.poll_events(), POLLIN | POLLOUT);
  EXPECT_EQ(s.error.rfind("127.0.0.1:" + std::to_string(l.port()) + ": send queue full: 10000 bytes refused", 0), 0u)
      << s.error;
  // Exactly up to the bound is allowed.
  const std::string rest = chunk(kBound - client.queued_bytes());
  ASSERT_TRUE(client.send(rest).ok());
  sent += rest;
  EXPECT_LE(client.queued_bytes(), kBound);

  std::string got;
  while (got.size() < sent.size()) {
    if (client.wants_write()) {
      ASSERT_TRUE(client.flush().ok());
    }
    if (!(wait_for(server.fd(), POLLIN) & POLLIN)) break;
    ASSERT_TRUE(server.read_available(got).ok());
  }
  EXPECT_EQ(got.size(), sent.size());
  EXPECT_TRUE(got == sent) << "bytes lost, repeated or out of order";
  EXPECT_EQ(client.queued_bytes(), 0u);
  EXPECT_EQ(client.refused_sends(), 1u);
}

TEST(Tcp, ReadsAreBoundedByMaxBytes) {
  TcpListener l = listen_loopback();
  TcpConnection client = connect_to(l.port());
  TcpConnection server = accept_one(l);
  ASSERT_TRUE(client.send(std::string(1000, 'x')).ok());
  ASSERT_NE(wait_for(server.fd(), POLLIN) & POLLIN, 0);
  std::string got;
  ASSERT_TRUE(server.read_available(got, 300).ok());
  EXPECT_EQ(got.size(), 300u);
  got += read_n(server, 700);
  EXPECT_EQ(got, std::string(1000, 'x'));
}

TEST(Tcp, AcceptsSeveralClientsEachOnItsOwnConnection) {
  TcpListener l = listen_loopback();
  std::vector<TcpConnection> clients;
  for (int i = 0; i < 3; ++i) clients.push_back(connect_to(l.port()));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(clients[static_cast<std::size_t>(i)].send(std::string(1, static_cast<char>('0' + i))).ok());

  std::vector<TcpConnection> accepted;
  for (int i = 0; i < 100 && accepted.size() < 3; ++i) {
    TcpConnection c;
    const TcpStatus s = l.accept(c);
    if (s.ok()) accepted.push_back(std::move(c));
    else ASSERT_EQ(s.code, Code::kPending) << s.error;
    if (s.code == Code::kPending) wait_for(l.fd(), POLLIN, 10);
  }
  ASSERT_EQ(accepted.size(), 3u);
  TcpConnection none;
  EXPECT_EQ(l.accept(none).code, Code::kPending);  // nobody else waits
  EXPECT_FALSE(none.is_open());
  for (std::size_t i = 0; i < 3; ++i) {
    // Each accepted connection is the client with that local port and got its byte.
    const std::string name = "127.0.0.1:" + std::to_string(local_port(clients[i].fd()));
    bool found = false;
    for (auto& a : accepted) {
      if (a.endpoint() != name) continue;
      found = true;
      EXPECT_EQ(read_n(a, 1), std::string(1, static_cast<char>('0' + i))) << name;
    }
    EXPECT_TRUE(found) << name;
  }
}

TEST(Tcp, ListenFailuresNameTheAddressAndLeaveNothingOpen) {
  TcpListener a = listen_loopback();
  TcpListener b;
  TcpStatus s = b.listen("127.0.0.1", a.port());
  EXPECT_EQ(s.code, Code::kFailed);
  EXPECT_EQ(s.error, "127.0.0.1:" + std::to_string(a.port()) + ": bind: Address already in use");
  EXPECT_FALSE(b.listening());
  EXPECT_TRUE(a.listening());
  s = b.listen("not-an-address", 2111);
  EXPECT_EQ(s.code, Code::kFailed);
  EXPECT_EQ(s.error, "not-an-address:2111: bad bind address (want a numeric IPv4 or IPv6 address)");
  TcpConnection c;
  EXPECT_EQ(b.accept(c).code, Code::kClosed);
}

TEST(Tcp, MovedConnectionsKeepTheirSocket) {
  TcpListener l = listen_loopback();
  TcpListener moved_listener = std::move(l);
  EXPECT_FALSE(l.listening());  // NOLINT(bugprone-use-after-move): moved-from is closed
  TcpConnection client = connect_to(moved_listener.port());
  TcpConnection server = accept_one(moved_listener);
  TcpConnection moved = std::move(client);
  EXPECT_EQ(client.fd(), -1);  // NOLINT(bugprone-use-after-move)
  ASSERT_TRUE(moved.send("m").ok());
  EXPECT_EQ(read_n(server, 1), "m");
}

}  // namespace
}  // namespace ssm::common
