#pragma once
// The one TCP layer of every process and test fake that speaks a device
// protocol (scanner_driver, ssm_sim, robot_bridge): POSIX sockets, never
// blocking, made to sit in the caller's poll() loop. No protocol knowledge.
//
// Poll: put fd() and poll_events() (POLLIN; POLLOUT while a connect is in
// progress or bytes are queued) into the pollfd array; after poll() call
// update_connect(), flush() and read_available() as revents say (each is
// harmless when nothing is ready). Only drain() waits, and only as long as
// it is told (a polite goodbye before close(), tests).
//
// Error convention: every operation that can fail returns a TcpStatus, a code
// and, unless kOk, one human-readable line naming the endpoint (host:port as
// the caller gave it, or the peer's numeric address) and the errno text:
//   "127.0.0.1:2111: connect: Connection refused"
//   "127.0.0.1:2111: connect timed out after 500 ms"
//   "127.0.0.1:41236: closed by the peer"
//   "127.0.0.1:2111: listen: Address already in use"
// Codes:
//   kOk       done (a read may have appended nothing: nothing was there)
//   kPending  not yet: a connect still in progress, no connection waiting to
//             be accepted, bytes still queued when drain() gave up
//   kFull     send() refused: the bytes would take the output queue past its
//             bound. Nothing of them was queued; the connection stays open.
//   kClosed   the connection is closed now (refused, timed out, reset, closed
//             by the peer, never opened); fd() is -1. Bytes read before the
//             close have been appended all the same.
//   kFailed   a listener operation failed and nothing changed (listen, an
//             accept error such as EMFILE, the listener stays open)
// Nothing throws; SIGPIPE is never raised (MSG_NOSIGNAL).
//
// Output queue bound: send() appends to a queue of at most
// TcpOptions::max_queued_bytes (default 64 KiB), then writes what the socket
// takes; the rest leaves on flush() when poll reports POLLOUT. A send that
// does not fit is refused whole and counted (refused_sends()), so the queue
// never grows without bound and a peer that stops reading never blocks the
// loop; whether to drop such a peer is the caller's decision.
#include <poll.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "ssm/core/base/time.hpp"

namespace ssm::common {

struct TcpStatus {
  enum class Code : std::uint8_t { kOk, kPending, kFull, kClosed, kFailed };
  Code code = Code::kOk;
  std::string error;  // empty when kOk

  bool ok() const { return code == Code::kOk; }
  bool closed() const { return code == Code::kClosed; }
};

struct TcpOptions {
  std::size_t max_queued_bytes = 64 * 1024;
  bool keep_alive = false;  // SO_KEEPALIVE (a half-open link is found eventually)
};

class TcpConnection {
 public:
  enum class State : std::uint8_t { kClosed, kConnecting, kConnected };
  static constexpr std::size_t kDefaultReadBytes = 64 * 1024;

  explicit TcpConnection(TcpOptions options = {}) : options_(options) {}
  ~TcpConnection() { close(); }
  TcpConnection(TcpConnection&& other) noexcept;
  TcpConnection& operator=(TcpConnection&& other) noexcept;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  // Starts connecting to host:port (numeric or resolvable; a name is resolved
  // here, which may block on DNS). kOk: connected at once; kPending: poll for
  // POLLOUT, then update_connect(); kClosed: failed at once. A connection
  // still open is closed first. TCP_NODELAY is set: lines and telegrams are
  // small and must not wait for Nagle.
  TcpStatus connect(const std::string& host, int port, core::TimeUs now_mono_us, core::DurationUs timeout_us);
  // While connecting: kOk once connected, kPending until then, kClosed when
  // the connect failed or now_mono_us has passed its deadline. Connected: kOk.
  TcpStatus update_connect(core::TimeUs now_mono_us);

  // Appends up to max_bytes that can be read now to `out`. kOk also while
  // connecting (nothing read); kClosed on EOF or an error.
  TcpStatus read_available(std::string& out, std::size_t max_bytes = kDefaultReadBytes);
  // Queues all of `bytes` (or none: kFull) and writes what the socket takes.
  // While connecting the bytes wait in the queue. kClosed on a write error.
  TcpStatus send(std::string_view bytes);
  // Writes what is queued (call on POLLOUT). kClosed on a write error.
  TcpStatus flush();
  // Waits up to timeout_ms for the queue to empty: kOk, kPending (time is
  // up), kClosed. The only call that blocks.
  TcpStatus drain(int timeout_ms);
  void close();

  State state() const { return state_; }
  bool connected() const { return state_ == State::kConnected; }
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  short poll_events() const;
  bool wants_write() const { return queued_bytes() > 0; }
  std::size_t queued_bytes() const { return out_.size() - out_pos_; }
  std::size_t max_queued_bytes() const { return options_.max_queued_bytes; }
  std::uint64_t refused_sends() const { return refused_sends_; }
  // "host:port": as given to connect(), or the peer's address when accepted.
  const std::string& endpoint() const { return endpoint_; }

 private:
  friend class TcpListener;
  void adopt(int fd, std::string endpoint);  // an accepted, connected socket
  TcpStatus fail(std::string what, int err);  // closes; kClosed naming endpoint and errno
  TcpStatus closed_status(std::string what);

  TcpOptions options_;
  int fd_ = -1;
  State state_ = State::kClosed;
  std::string endpoint_;
  core::TimeUs connect_deadline_us_ = 0;
  core::DurationUs connect_timeout_us_ = 0;
  std::string out_;          // queued bytes are out_[out_pos_..]
  std::size_t out_pos_ = 0;  // sent prefix, dropped when it is worth it (no erase per write)
  std::uint64_t refused_sends_ = 0;
};

class TcpListener {
 public:
  TcpListener() = default;
  ~TcpListener() { close(); }
  TcpListener(TcpListener&& other) noexcept;
  TcpListener& operator=(TcpListener&& other) noexcept;
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  // Listens on bind_address:port (numeric IPv4 or IPv6; port 0 picks a free
  // one, see port()). SO_REUSEADDR: a restarted server gets its port back at
  // once. kOk or kFailed; a listener still open is closed first.
  TcpStatus listen(const std::string& bind_address, int port, int backlog = 8);
  // Accepts one waiting connection into `out` (connected, non-blocking,
  // TCP_NODELAY, with `options`): kOk, kPending when none waits, kFailed on
  // an accept error (the listener stays open), kClosed when not listening.
  TcpStatus accept(TcpConnection& out, TcpOptions options = {});
  void close();

  bool listening() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  short poll_events() const { return fd_ >= 0 ? POLLIN : 0; }
  int port() const { return port_; }
  const std::string& endpoint() const { return endpoint_; }  // "bind_address:port"

 private:
  int fd_ = -1;
  int port_ = 0;
  std::string endpoint_;
};

}  // namespace ssm::common
