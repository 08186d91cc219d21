#pragma once
// A robot controller for the bridge's process tests: a real TCP server on an
// ephemeral 127.0.0.1 port that speaks the controller side of
// robot_bridge/PROTOCOL.md by hand (the test decides every line it sends) and
// records every line the bridge sends, acknowledging each unless told not to.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssm::robot_bridge::test {

class FakeController {
 public:
  FakeController() {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (listen_fd_ < 0) throw std::runtime_error("socket");
    const int one = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 4) != 0)
      throw std::runtime_error("bind/listen");
    socklen_t len = sizeof a;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~FakeController() {
    close_peer();
    if (listen_fd_ >= 0) ::close(listen_fd_);
  }
  FakeController(const FakeController&) = delete;
  FakeController& operator=(const FakeController&) = delete;

  int port() const { return port_; }
  bool connected() const { return fd_ >= 0; }

  // Accepts a pending connection (non-blocking); true when connected.
  bool try_accept() {
    if (fd_ >= 0) return true;
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) return false;
    fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    return fd_ >= 0;
  }

  void send(const std::string& bytes) {
    std::size_t off = 0;
    while (fd_ >= 0 && off < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
      if (n > 0) off += static_cast<std::size_t>(n);
      else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 100);
      } else {
        close_peer();
      }
    }
  }

  // Reads what the bridge sent; complete lines go to lines() (and are ACKed OK
  // when auto_ack). False when the bridge closed the connection.
  bool poll_lines() {
    if (fd_ < 0) return false;
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n > 0) {
        partial_.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n == 0) {
        close_peer();
        return false;
      }
      break;  // EAGAIN
    }
    for (std::size_t nl; (nl = partial_.find('\n')) != std::string::npos;) {
      const std::string line = partial_.substr(0, nl);
      partial_.erase(0, nl + 1);
      lines_.push_back(line);
      if (auto_ack) {
        const auto sp = line.find(' ');
        if (sp != std::string::npos) {
          const auto sp2 = line.find(' ', sp + 1);
          send("ACK " + line.substr(sp + 1, sp2 == std::string::npos ? std::string::npos : sp2 - sp - 1) + " OK\n");
        }
      }
    }
    return true;
  }

  void close_peer() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    partial_.clear();
  }

  const std::vector<std::string>& lines() const { return lines_; }
  // Lines other than heartbeats, with the seq removed: "STOP", "RESUME", "SLOW 0.25".
  std::vector<std::string> commands() const {
    std::vector<std::string> out;
    for (const auto& l : lines_) {
      if (l.rfind("HB ", 0) == 0) continue;
      const auto sp = l.find(' ');
      const auto sp2 = l.find(' ', sp + 1);
      out.push_back(l.substr(0, sp) + (sp2 == std::string::npos ? "" : l.substr(sp2)));
    }
    return out;
  }
  void clear_lines() { lines_.clear(); }

  bool auto_ack = true;

 private:
  int listen_fd_ = -1;
  int fd_ = -1;
  int port_ = 0;
  std::string partial_;
  std::vector<std::string> lines_;
};

}  // namespace ssm::robot_bridge::test
