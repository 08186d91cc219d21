#include "tcp_client.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ssm::scanner_driver {

namespace {
std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }
}  // namespace

bool TcpClient::connect(const std::string& host, int port, int timeout_ms) {
  close();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &res); rc != 0) {
    error_ = "resolve " + host + ": " + ::gai_strerror(rc);
    return false;
  }
  error_ = "no address for " + host;
  for (addrinfo* ai = res; ai; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      error_ = errno_text("socket");
      continue;
    }
    int rc = ::connect(fd, ai->ai_addr, ai->ai_addrlen);
    if (rc < 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, timeout_ms);
      if (rc == 0) {
        error_ = "connect timed out after " + std::to_string(timeout_ms) + " ms";
        ::close(fd);
        continue;
      }
      int so_error = 0;
      socklen_t len = sizeof so_error;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
      if (rc < 0 || so_error != 0) {
        errno = rc < 0 ? errno : so_error;
        error_ = errno_text("connect");
        ::close(fd);
        continue;
      }
    } else if (rc < 0) {
      error_ = errno_text("connect");
      ::close(fd);
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    fd_ = fd;
    error_.clear();
    break;
  }
  ::freeaddrinfo(res);
  return fd_ >= 0;
}

bool TcpClient::send_all(std::string_view bytes, int timeout_ms) {
  while (!bytes.empty() && fd_ >= 0) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, timeout_ms) > 0) continue;
      error_ = "send timed out";
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      error_ = errno_text("send");
    }
    close();
    return false;
  }
  return fd_ >= 0;
}

std::optional<std::string> TcpClient::read(int timeout_ms) {
  if (fd_ < 0) return std::nullopt;
  pollfd p{fd_, POLLIN, 0};
  const int rc = ::poll(&p, 1, timeout_ms);
  if (rc < 0) return errno == EINTR ? std::optional<std::string>{std::string{}} : std::nullopt;
  if (rc == 0) return std::string{};
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      if (static_cast<std::size_t>(n) < sizeof buf || out.size() >= (1u << 20)) break;
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n < 0 && errno == EINTR) continue;
    error_ = n == 0 ? "connection closed by the scanner" : errno_text("recv");
    close();
    // Bytes read before the close are still delivered; the caller sees the
    // close on the next call.
    if (!out.empty()) return out;
    return std::nullopt;
  }
  return out;
}

void TcpClient::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace ssm::scanner_driver
