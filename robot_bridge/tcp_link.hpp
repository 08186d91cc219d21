#pragma once
// A non-blocking TCP client connection: connect without blocking the loop,
// read what is there, write small lines (kept in a bounded buffer when the
// socket is momentarily full). No protocol knowledge.
#include <string>
#include <string_view>

namespace ssm::robot_bridge {

class TcpLink {
 public:
  TcpLink() = default;
  ~TcpLink() { close(); }
  TcpLink(const TcpLink&) = delete;
  TcpLink& operator=(const TcpLink&) = delete;

  enum class State { kClosed, kConnecting, kConnected };

  // Starts connecting to host:port (numeric or resolvable host). False with
  // `error` when it fails at once.
  bool start_connect(const std::string& host, int port, std::string& error);
  // While kConnecting: call when the socket is writable; false with `error`
  // when the connection failed.
  bool finish_connect(std::string& error);

  enum class Read { kData, kNothing, kClosed };
  // Appends what can be read now to `out`. kClosed: peer closed or error.
  Read read_some(std::string& out, std::string& error);

  // Queues and sends; false (with `error`) when the link is broken or the
  // peer has not read for so long that the buffer limit is reached.
  bool write(std::string_view bytes, std::string& error);
  // Sends what is queued (call when writable).
  bool flush(std::string& error);
  bool wants_write() const { return !out_.empty(); }

  void close();
  State state() const { return state_; }
  int fd() const { return fd_; }

 private:
  static constexpr std::size_t kMaxQueuedBytes = 64 * 1024;
  int fd_ = -1;
  State state_ = State::kClosed;
  std::string out_;
};

}  // namespace ssm::robot_bridge
