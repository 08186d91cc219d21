#pragma once
// A robot controller for the bridge's process tests: a real TCP server
// (common::TcpListener) on an ephemeral 127.0.0.1 port that speaks the
// controller side of robot_bridge/PROTOCOL.md by hand (the test decides every
// line it sends) and records every line the bridge sends, acknowledging each
// unless told not to.
#include <stdexcept>
#include <string>
#include <vector>

#include "ssm/common/tcp.hpp"

namespace ssm::robot_bridge::test {

class FakeController {
 public:
  FakeController() {
    if (const auto st = listener_.listen("127.0.0.1", 0); !st.ok()) throw std::runtime_error(st.error);
  }

  int port() const { return listener_.port(); }
  bool connected() const { return peer_.connected(); }

  // Accepts a pending connection (non-blocking); true when connected.
  bool try_accept() {
    if (peer_.connected()) return true;
    return listener_.accept(peer_).ok();
  }

  void send(const std::string& bytes) {
    if (!peer_.connected()) return;
    if (!peer_.send(bytes).ok() || !peer_.drain(100).ok()) close_peer();
  }

  // Reads what the bridge sent; complete lines go to lines() (and are ACKed OK
  // when auto_ack). False when the bridge closed the connection.
  bool poll_lines() {
    if (!peer_.connected()) return false;
    const bool open = !peer_.read_available(partial_).closed();
    for (std::size_t nl; (nl = partial_.find('\n')) != std::string::npos;) {
      const std::string line = partial_.substr(0, nl);
      partial_.erase(0, nl + 1);
      lines_.push_back(line);
      if (auto_ack && open) {
        const auto sp = line.find(' ');
        if (sp != std::string::npos) {
          const auto sp2 = line.find(' ', sp + 1);
          send("ACK " + line.substr(sp + 1, sp2 == std::string::npos ? std::string::npos : sp2 - sp - 1) + " OK\n");
        }
      }
    }
    if (!open) close_peer();
    return open;
  }

  void close_peer() {
    peer_.close();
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
  common::TcpListener listener_;
  common::TcpConnection peer_;
  std::string partial_;
  std::vector<std::string> lines_;
};

}  // namespace ssm::robot_bridge::test
