#pragma once
// A loopback TCP client for the simulator's device tests.
#include <poll.h>

#include "ssm/common/clock.hpp"
#include "ssm/common/tcp.hpp"

namespace ssm::sim::test {

// A client of 127.0.0.1:port once the handshake is done (or closed: `status` says why).
inline common::TcpConnection connect_to(int port, common::TcpStatus* status = nullptr) {
  common::TcpConnection c;
  const common::SystemClock clock;
  common::TcpStatus st = c.connect("127.0.0.1", port, clock.now_mono(), 1'000'000);
  for (int i = 0; i < 100 && st.code == common::TcpStatus::Code::kPending; ++i) {
    pollfd p{c.fd(), c.poll_events(), 0};
    ::poll(&p, 1, 10);
    st = c.update_connect(clock.now_mono());
  }
  if (status) *status = st;
  return c;
}

}  // namespace ssm::sim::test
