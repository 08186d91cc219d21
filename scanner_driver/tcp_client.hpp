#pragma once
// A TCP connection to a scanner: connect with a timeout, non-blocking reads.
// Only the socket plumbing lives here; the protocol is in core (cola_stream).
#include <optional>
#include <string>
#include <string_view>

namespace ssm::scanner_driver {

class TcpClient {
 public:
  TcpClient() = default;
  ~TcpClient() { close(); }
  TcpClient(const TcpClient&) = delete;
  TcpClient& operator=(const TcpClient&) = delete;

  // Connects within timeout_ms; on failure returns false and error() says why.
  bool connect(const std::string& host, int port, int timeout_ms);
  // Sends all bytes (blocking up to timeout_ms); false when the peer is gone.
  bool send_all(std::string_view bytes, int timeout_ms);
  // Waits up to timeout_ms for data. nullopt: connection closed or failed
  // (error() says why); empty string: nothing arrived in time.
  std::optional<std::string> read(int timeout_ms);
  void close();

  bool open() const { return fd_ >= 0; }
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string error_;
};

}  // namespace ssm::scanner_driver
