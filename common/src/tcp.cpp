#include "ssm/common/tcp.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

namespace ssm::common {

namespace {

using Code = TcpStatus::Code;

// "host:port", with an IPv6 literal in brackets.
std::string endpoint_name(const std::string& host, int port) {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

std::string endpoint_name(const sockaddr_storage& a) {
  char host[INET6_ADDRSTRLEN] = "?";
  int port = 0;
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    ::inet_ntop(AF_INET, &v4.sin_addr, host, sizeof host);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    ::inet_ntop(AF_INET6, &v6.sin6_addr, host, sizeof host);
    port = ntohs(v6.sin6_port);
  }
  return endpoint_name(host, port);
}

TcpStatus status(Code code, const std::string& endpoint, const std::string& what) {
  return {code, endpoint + ": " + what};
}

TcpStatus errno_status(Code code, const std::string& endpoint, const std::string& what, int err) {
  return status(code, endpoint, what + ": " + std::strerror(err));
}

void set_flag(int fd, int level, int option) {
  const int one = 1;
  ::setsockopt(fd, level, option, &one, sizeof one);
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

// ---------------------------------------------------------------- connection

TcpConnection::TcpConnection(TcpConnection&& other) noexcept { *this = std::move(other); }

TcpConnection& TcpConnection::operator=(TcpConnection&& other) noexcept {
  if (this == &other) return *this;
  close();
  options_ = other.options_;
  fd_ = std::exchange(other.fd_, -1);
  state_ = std::exchange(other.state_, State::kClosed);
  endpoint_ = std::move(other.endpoint_);
  connect_deadline_us_ = other.connect_deadline_us_;
  connect_timeout_us_ = other.connect_timeout_us_;
  out_ = std::move(other.out_);
  out_pos_ = std::exchange(other.out_pos_, 0);
  refused_sends_ = other.refused_sends_;
  other.out_.clear();
  return *this;
}

TcpStatus TcpConnection::fail(std::string what, int err) {
  close();
  return errno_status(Code::kClosed, endpoint_, what, err);
}

TcpStatus TcpConnection::closed_status(std::string what) { return status(Code::kClosed, endpoint_, what); }

void TcpConnection::adopt(int fd, std::string endpoint) {
  close();
  fd_ = fd;
  state_ = State::kConnected;
  endpoint_ = std::move(endpoint);
  set_flag(fd_, IPPROTO_TCP, TCP_NODELAY);
  if (options_.keep_alive) set_flag(fd_, SOL_SOCKET, SO_KEEPALIVE);
}

TcpStatus TcpConnection::connect(const std::string& host, int port, core::TimeUs now_mono_us,
                                 core::DurationUs timeout_us) {
  close();
  endpoint_ = endpoint_name(host, port);
  if (port < 1 || port > 65535) return closed_status("port out of range 1..65535");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &res); rc != 0)
    return closed_status("cannot resolve '" + host + "': " + ::gai_strerror(rc));
  int last_errno = EADDRNOTAVAIL;
  std::string last_call = "connect";
  for (addrinfo* ai = res; ai && fd_ < 0; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      last_errno = errno;
      last_call = "socket";
      continue;
    }
    set_flag(fd, IPPROTO_TCP, TCP_NODELAY);
    if (options_.keep_alive) set_flag(fd, SOL_SOCKET, SO_KEEPALIVE);
    if (::connect(fd, ai->ai_addr, ai->ai_addrlen) == 0) {
      fd_ = fd;
      state_ = State::kConnected;
    } else if (errno == EINPROGRESS) {
      fd_ = fd;
      state_ = State::kConnecting;
    } else {
      last_errno = errno;
      last_call = "connect";
      ::close(fd);
    }
  }
  ::freeaddrinfo(res);
  if (fd_ < 0) return errno_status(Code::kClosed, endpoint_, last_call, last_errno);
  connect_timeout_us_ = timeout_us;
  connect_deadline_us_ = now_mono_us + timeout_us;
  return state_ == State::kConnected ? TcpStatus{} : TcpStatus{Code::kPending, {}};
}

TcpStatus TcpConnection::update_connect(core::TimeUs now_mono_us) {
  if (state_ == State::kConnected) return {};
  if (state_ == State::kClosed) return closed_status("not connected");
  int err = 0;
  socklen_t len = sizeof err;
  if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
  if (err != 0) return fail("connect", err);
  // Writable without a pending error: the handshake is done.
  pollfd p{fd_, POLLOUT, 0};
  if (::poll(&p, 1, 0) > 0 && (p.revents & POLLOUT)) {
    state_ = State::kConnected;
    return flush();  // what was sent while connecting
  }
  if (now_mono_us >= connect_deadline_us_) {
    close();
    return closed_status("connect timed out after " + std::to_string(connect_timeout_us_ / 1000) + " ms");
  }
  return {Code::kPending, {}};
}

TcpStatus TcpConnection::read_available(std::string& out, std::size_t max_bytes) {
  if (state_ == State::kConnecting) return {};
  if (state_ == State::kClosed) return closed_status("not connected");
  char buf[16384];
  std::size_t got = 0;
  while (got < max_bytes) {
    const std::size_t want = std::min(sizeof buf, max_bytes - got);
    const ssize_t n = ::recv(fd_, buf, want, 0);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      got += static_cast<std::size_t>(n);
      if (static_cast<std::size_t>(n) < want) break;  // drained
      continue;
    }
    if (n == 0) {
      close();
      return closed_status("closed by the peer");
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    return fail("recv", errno);
  }
  return {};
}

TcpStatus TcpConnection::send(std::string_view bytes) {
  if (state_ == State::kClosed) return closed_status("not connected");
  if (queued_bytes() + bytes.size() > options_.max_queued_bytes) {
    ++refused_sends_;
    return status(Code::kFull, endpoint_,
                  "send queue full: " + std::to_string(bytes.size()) + " bytes refused, " +
                      std::to_string(queued_bytes()) + " of " + std::to_string(options_.max_queued_bytes) +
                      " queued (the peer is not reading)");
  }
  out_.append(bytes);
  return state_ == State::kConnected ? flush() : TcpStatus{};
}

TcpStatus TcpConnection::flush() {
  if (state_ == State::kClosed) return closed_status("not connected");
  if (state_ == State::kConnecting) return {};
  while (queued_bytes() > 0) {
    const ssize_t n = ::send(fd_, out_.data() + out_pos_, queued_bytes(), MSG_NOSIGNAL);
    if (n > 0) {
      out_pos_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    return fail("send", n < 0 ? errno : EPIPE);
  }
  if (out_pos_ == out_.size()) {
    out_.clear();
    out_pos_ = 0;
  } else if (out_pos_ >= out_.size() / 2) {
    out_.erase(0, out_pos_);  // amortised: at most once per half a queue sent
    out_pos_ = 0;
  }
  return {};
}

TcpStatus TcpConnection::drain(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (state_ == State::kConnected) {
      if (TcpStatus s = flush(); !s.ok()) return s;
      if (queued_bytes() == 0) return {};
    } else if (state_ == State::kClosed) {
      return closed_status("not connected");
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0)
      return status(Code::kPending, endpoint_,
                    std::to_string(queued_bytes()) + " bytes still queued after " + std::to_string(timeout_ms) + " ms");
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, static_cast<int>(left.count()));
    // Still connecting: this wait is bounded by timeout_ms, not by the
    // connect deadline (which is on the caller's clock).
    if (state_ == State::kConnecting) {
      if (TcpStatus s = update_connect(connect_deadline_us_ - 1); s.closed()) return s;
    }
  }
}

void TcpConnection::close() {
  close_fd(fd_);
  state_ = State::kClosed;
  out_.clear();
  out_pos_ = 0;
}

short TcpConnection::poll_events() const {
  switch (state_) {
    case State::kConnecting: return POLLOUT;
    case State::kConnected: return static_cast<short>(POLLIN | (wants_write() ? POLLOUT : 0));
    case State::kClosed: break;
  }
  return 0;
}

// ------------------------------------------------------------------ listener

TcpListener::TcpListener(TcpListener&& other) noexcept { *this = std::move(other); }

TcpListener& TcpListener::operator=(TcpListener&& other) noexcept {
  if (this == &other) return *this;
  close();
  fd_ = std::exchange(other.fd_, -1);
  port_ = other.port_;
  endpoint_ = std::move(other.endpoint_);
  return *this;
}

TcpStatus TcpListener::listen(const std::string& bind_address, int port, int backlog) {
  close();
  endpoint_ = endpoint_name(bind_address, port);
  port_ = port;
  if (port < 0 || port > 65535) return status(Code::kFailed, endpoint_, "port out of range 0..65535");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICHOST | AI_NUMERICSERV | AI_PASSIVE;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (::getaddrinfo(bind_address.c_str(), service.c_str(), &hints, &res) != 0 || !res)
    return status(Code::kFailed, endpoint_, "bad bind address (want a numeric IPv4 or IPv6 address)");
  int fd = ::socket(res->ai_family, res->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, res->ai_protocol);
  TcpStatus st;
  if (fd < 0) {
    st = errno_status(Code::kFailed, endpoint_, "socket", errno);
  } else {
    set_flag(fd, SOL_SOCKET, SO_REUSEADDR);
    if (::bind(fd, res->ai_addr, res->ai_addrlen) != 0) st = errno_status(Code::kFailed, endpoint_, "bind", errno);
    else if (::listen(fd, backlog) != 0) st = errno_status(Code::kFailed, endpoint_, "listen", errno);
  }
  ::freeaddrinfo(res);
  if (!st.ok()) {
    close_fd(fd);
    return st;
  }
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = a.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6&>(a).sin6_port)
                                  : ntohs(reinterpret_cast<sockaddr_in&>(a).sin_port);
  endpoint_ = endpoint_name(bind_address, port_);
  fd_ = fd;
  return {};
}

TcpStatus TcpListener::accept(TcpConnection& out, TcpOptions options) {
  if (fd_ < 0) return status(Code::kClosed, endpoint_, "not listening");
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  for (;;) {
    const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&a), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd >= 0) {
      out = TcpConnection(options);
      out.adopt(fd, endpoint_name(a));
      return {};
    }
    if (errno == EINTR) continue;
    // A connection reset before it was accepted is gone: not an error of ours.
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNABORTED) return {Code::kPending, {}};
    return errno_status(Code::kFailed, endpoint_, "accept", errno);
  }
}

void TcpListener::close() { close_fd(fd_); }

}  // namespace ssm::common
