#pragma once
// Non-blocking TCP plumbing for the simulator's device servers: a listening
// socket and connected peers with a bounded output queue, so that a slow or
// vanished client can never stall the world loop.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace ssm::sim {

// Opens a non-blocking listening socket; throws std::runtime_error naming the address.
int listen_tcp(const std::string& bind_address, int port);

class Peer {
 public:
  explicit Peer(int fd) : fd_(fd) {}
  ~Peer();
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  int fd() const { return fd_; }
  bool open() const { return fd_ >= 0; }
  bool wants_write() const { return !out_.empty(); }
  // Queues bytes and tries to send them now; a peer that falls more than
  // kMaxQueuedBytes behind is closed.
  void send(std::string_view bytes);
  void flush();
  // Reads what is available; nothing when closed (then open() is false).
  std::optional<std::string> read_available();
  void close();

  static constexpr std::size_t kMaxQueuedBytes = 4 * 1024 * 1024;

 private:
  int fd_;
  std::string out_;
};

// Accepts one pending connection (non-blocking fd), or -1.
int accept_peer(int listen_fd);

}  // namespace ssm::sim
