#include "robot_bridge/tcp_link.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ssm::robot_bridge {

namespace {
std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }
}  // namespace

bool TcpLink::start_connect(const std::string& host, int port, std::string& error) {
  close();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &res); rc != 0) {
    error = "cannot resolve '" + host + "': " + gai_strerror(rc);
    return false;
  }
  error = "no address for '" + host + "'";
  for (addrinfo* ai = res; ai; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      error = errno_text("socket");
      continue;
    }
    // Lines are tiny and latency matters (a STOP must not wait for Nagle).
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof one);
    if (::connect(fd, ai->ai_addr, ai->ai_addrlen) == 0) {
      fd_ = fd;
      state_ = State::kConnected;
      break;
    }
    if (errno == EINPROGRESS) {
      fd_ = fd;
      state_ = State::kConnecting;
      break;
    }
    error = errno_text("connect");
    ::close(fd);
  }
  ::freeaddrinfo(res);
  if (fd_ >= 0) error.clear();
  return fd_ >= 0;
}

bool TcpLink::finish_connect(std::string& error) {
  if (state_ != State::kConnecting) return state_ == State::kConnected;
  int err = 0;
  socklen_t len = sizeof err;
  if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
  if (err != 0) {
    error = std::string("connect: ") + std::strerror(err);
    close();
    return false;
  }
  state_ = State::kConnected;
  return true;
}

TcpLink::Read TcpLink::read_some(std::string& out, std::string& error) {
  if (state_ != State::kConnected) return Read::kNothing;
  char buf[4096];
  bool got = false;
  for (int i = 0; i < 16; ++i) {  // bounded: let the loop serve LCM too
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      got = true;
      if (static_cast<std::size_t>(n) < sizeof buf) break;
      continue;
    }
    if (n == 0) {
      error = "connection closed by the controller";
      return Read::kClosed;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    error = errno_text("recv");
    return Read::kClosed;
  }
  return got ? Read::kData : Read::kNothing;
}

bool TcpLink::write(std::string_view bytes, std::string& error) {
  if (state_ != State::kConnected) {
    error = "not connected";
    return false;
  }
  if (out_.size() + bytes.size() > kMaxQueuedBytes) {
    error = "controller is not reading (send buffer full)";
    return false;
  }
  out_.append(bytes);
  return flush(error);
}

bool TcpLink::flush(std::string& error) {
  while (!out_.empty()) {
    const ssize_t n = ::send(fd_, out_.data(), out_.size(), MSG_NOSIGNAL);
    if (n > 0) {
      out_.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    error = errno_text("send");
    return false;
  }
  return true;
}

void TcpLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = State::kClosed;
  out_.clear();
}

}  // namespace ssm::robot_bridge
