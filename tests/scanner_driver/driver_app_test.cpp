#include "driver_app.hpp"

#include <gtest/gtest.h>
#include <poll.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/health_test_util.hpp"
#include "core/devices/cola_test_util.hpp"
#include "ssm/common/auth_config.hpp"
#include "ssm/common/clock.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/common/tcp.hpp"
#include "ssm/core/devices/cola_a.hpp"
#include "ssm/laser_scan_t.hpp"

namespace ssm::scanner_driver {
namespace {

namespace cola = core::cola;
using ssm::test::metric;

// A one-client scanner on an ephemeral loopback port, driven from the test thread.
class TestScanner {
 public:
  TestScanner() {
    const common::TcpStatus st = listener_.listen("127.0.0.1", 0, 1);
    EXPECT_TRUE(st.ok()) << st.error;
  }
  int port() const { return listener_.port(); }
  // Accepts the driver's connection (it connects in run_once; the backlog
  // holds it) and returns its request (what came within 1 s).
  std::string accept_and_read_request() {
    pollfd p{listener_.fd(), POLLIN, 0};
    if (::poll(&p, 1, 1000) <= 0 || !listener_.accept(client_).ok()) return {};
    std::string request;
    for (int i = 0; i < 100 && request.find('\x03') == std::string::npos; ++i) {
      pollfd c{client_.fd(), POLLIN, 0};
      ::poll(&c, 1, 10);
      if (client_.read_available(request).closed()) break;
    }
    return request;
  }
  void send(const std::string& bytes) {
    ASSERT_TRUE(client_.send(bytes).ok());
    ASSERT_TRUE(client_.drain(1000).ok());
  }
  void drop_client() { client_.close(); }

 private:
  common::TcpListener listener_;
  common::TcpConnection client_;
};

// A 1081-beam scan k: ranges 1000 + k mm, measured at device time scan_us, sent at tx_us.
std::string telegram(std::uint32_t k, std::uint32_t scan_us, std::uint32_t tx_us) {
  return ssm::test::scan_telegram(k, scan_us, tx_us, 1081);
}

// The cell's demo key, as the launch files pass it (--key-file config/keys/demo_cell.key).
core::AuthKey demo_key() { return common::load_key_or_throw(std::string(SSM_SOURCE_DIR) + "/config/keys/demo_cell.key"); }

struct Received {
  std::vector<ssm::laser_scan_t> scans;
  std::vector<std::vector<std::uint8_t>> scan_bytes;   // as received, for tag checks
  std::vector<ssm::health_t> health;
  void on_scan(const lcm::ReceiveBuffer* rb, const std::string&, const ssm::laser_scan_t* m) {
    scans.push_back(*m);
    const auto* p = static_cast<const std::uint8_t*>(rb->data);
    scan_bytes.emplace_back(p, p + rb->data_size);
  }
  void on_health(const lcm::ReceiveBuffer*, const std::string&, const ssm::health_t* m) { health.push_back(*m); }
};

class DriverAppTest : public ::testing::Test {
 protected:
  DriverAppTest() : lcm_("memq://") {
    lcm_.subscribe("SCAN_t", &Received::on_scan, &rx_);
    lcm_.subscribe("HEALTH", &Received::on_health, &rx_);
  }
  DriverOptions options() {
    DriverOptions o;
    o.id = "t";
    o.host = "127.0.0.1";
    o.port = scanner_.port();
    o.poll_ms = 20;
    o.key = demo_key();
    return o;
  }
  void pump(DriverApp& app, int turns) {
    for (int i = 0; i < turns; ++i) {
      app.run_once();
      while (lcm_.handleTimeout(0) > 0) {
      }
    }
  }

  lcm::LCM lcm_;
  Received rx_;
  TestScanner scanner_;
  common::ManualClock clock_{1'700'000'000'000'000};
};

TEST_F(DriverAppTest, StampsScansWithTheMinimumOffsetAndSplitsNothing) {
  DriverApp app(lcm_, clock_, options());
  const core::TimeUs host0 = clock_.now_utime();
  app.run_once();  // connects and sends the request
  ASSERT_TRUE(app.connected());
  EXPECT_EQ(scanner_.accept_and_read_request(), cola::frame("sEN LMDscandata 1"));
  scanner_.send(cola::frame("sEA LMDscandata 1"));
  // Transport delays (arrival - transmission) 5, 2, 9, 3 ms: the estimate is
  // the running minimum, allowed to rise by 100 ppm of device time (4 us per
  // 40 ms scan): offsets 5000, 2000, 2004, 2008 us.
  const std::vector<core::DurationUs> delays{5000, 2000, 9000, 3000};
  const std::vector<core::DurationUs> offsets{5000, 2000, 2004, 2008};
  for (std::uint32_t k = 0; k < delays.size(); ++k) {
    const std::uint32_t scan_us = 1'000'000 + 40'000 * k, tx_us = scan_us + 200'000;
    clock_.set_us(host0 + tx_us + delays[k]);
    const std::string t = telegram(k, scan_us, tx_us);
    scanner_.send(t.substr(0, 1000));  // split across reads
    pump(app, 2);
    EXPECT_EQ(rx_.scans.size(), k) << "a partial telegram was published";
    scanner_.send(t.substr(1000));
    pump(app, 3);
    ASSERT_EQ(rx_.scans.size(), k + 1);
    const auto& m = rx_.scans.back();
    EXPECT_EQ(m.utime, host0 + scan_us + offsets[k]) << "scan " << k;
    EXPECT_EQ(m.device_utime, scan_us);
    EXPECT_EQ(m.seq, static_cast<int32_t>(k));
    EXPECT_EQ(m.scanner_id, "t");
    ASSERT_EQ(m.nranges, 1081);
    EXPECT_FLOAT_EQ(m.ranges_m[540], (1000.0f + static_cast<float>(k)) / 1000.0f);
    EXPECT_NEAR(m.angle_min_rad, -135.0 * M_PI / 180.0, 1e-12);
    EXPECT_NEAR(m.angle_increment_rad, 0.25 * M_PI / 180.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.scan_time_s, 0.04);
  }
  EXPECT_EQ(app.clock_offset().offset_us(), host0 + 2008);
  EXPECT_EQ(app.malformed(), 0u);
}

// The device clock is mapped onto the monotonic clock and then onto the wall
// clock as it reads now: a wall-clock step (here +0.5 s, below the estimator's
// 1 s jump threshold) moves the stamps with it at once. Mapped onto the wall
// clock directly, the running minimum would keep the old offset and the scans
// would look 0.5 s old for as long as the drift allowance takes to catch up
// (100 ppm: over an hour), which is a stale-input STOP all that time.
TEST_F(DriverAppTest, StampsFollowAWallClockStepAtOnce) {
  DriverApp app(lcm_, clock_, options());
  const core::TimeUs host0 = clock_.now_utime();
  app.run_once();
  scanner_.accept_and_read_request();
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint32_t scan_us = 1'000'000 + 40'000 * k, tx_us = scan_us + 200'000;
    if (k == 0) clock_.set_us(host0 + tx_us + 2'000);  // 2 ms transport delay throughout
    else clock_.advance_us(40'000);
    if (k == 2) clock_.step_utime(500'000);
    scanner_.send(telegram(k, scan_us, tx_us));
    pump(app, 3);
    ASSERT_EQ(rx_.scans.size(), k + 1);
    const core::DurationUs step_us = k >= 2 ? 500'000 : 0;
    EXPECT_EQ(rx_.scans.back().utime, host0 + scan_us + 2'000 + step_us) << "scan " << k;
  }
}

TEST_F(DriverAppTest, MalformedTelegramsAreCountedAndTheConnectionLossReported) {
  DriverApp app(lcm_, clock_, options());
  app.run_once();
  scanner_.accept_and_read_request();
  std::string bad = telegram(1, 1000, 2000);
  bad.replace(bad.find("DIST1"), 5, "DIST1 ZZ");  // non-hex scale
  scanner_.send(telegram(0, 0, 1000) + bad + "junk" + telegram(2, 80000, 81000));
  pump(app, 3);
  ASSERT_EQ(rx_.scans.size(), 2u);
  EXPECT_EQ(rx_.scans[1].seq, 2);
  EXPECT_EQ(app.malformed(), 1u);

  scanner_.drop_client();
  clock_.advance_us(100'000);
  pump(app, 3);
  EXPECT_FALSE(app.connected());
  ASSERT_FALSE(rx_.health.empty());
  const auto& h = rx_.health.back();
  EXPECT_EQ(h.level, ssm::health_t::LEVEL_ERROR);
  EXPECT_EQ(metric(h, "connected"), 0.0);
  EXPECT_EQ(metric(h, "disconnects"), 1.0);
  EXPECT_EQ(metric(h, "malformed_telegrams"), 1.0);
  EXPECT_NE(h.status_text.find("disconnected"), std::string::npos) << h.status_text;

  // The first retry is due 0.1 s after the loss on the monotonic clock; the
  // listener is still there. A wall-clock step back (NTP) must not delay it.
  clock_.step_utime(-10'000'000);
  clock_.advance_us(150'000);
  pump(app, 1);
  EXPECT_TRUE(app.connected());
  EXPECT_EQ(app.reconnects(), 1u);
}

TEST_F(DriverAppTest, ScansAreSignedAsTheScannerAndVerifyWithTheDemoKey) {
  const core::TimeUs start_utime = clock_.now_utime();
  DriverApp app(lcm_, clock_, options());
  app.run_once();
  scanner_.accept_and_read_request();
  scanner_.send(telegram(0, 0, 1000) + telegram(1, 40000, 41000));
  clock_.advance_us(2000);
  pump(app, 3);
  ASSERT_EQ(rx_.scans.size(), 2u);

  common::InputAuth auth;
  auth.sender = "scanner_t";   // the default sender: scanner_<id>
  auth.keys = {demo_key()};
  auth.max_age_us = 1'000'000;
  auth.max_future_us = 1'000'000;
  common::SignedInput input("SCAN_t", auth, nullptr, "scan_t_");
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& m = rx_.scans[k];
    EXPECT_EQ(m.sender, "scanner_t");
    // The sequence starts at the start-up time in us: a restarted driver continues above its old numbers.
    EXPECT_EQ(m.sender_seq, start_utime + 1 + static_cast<std::int64_t>(k));
    EXPECT_EQ(m.sent_utime, clock_.now_utime());
    const auto& bytes = rx_.scan_bytes[k];
    EXPECT_EQ(common::check_bytes(bytes.data(), bytes.size(), auth.keys), core::TagCheck::kValid);
    EXPECT_TRUE(input.accept(bytes.data(), bytes.size(), m, clock_.now_utime(), clock_.now_mono())) << "scan " << k;
  }
  core::AuthKey other = demo_key();
  other[0] ^= 1;
  const std::vector<core::AuthKey> wrong{other};
  EXPECT_EQ(common::check_bytes(rx_.scan_bytes[0].data(), rx_.scan_bytes[0].size(), wrong), core::TagCheck::kInvalid);
}

TEST_F(DriverAppTest, SenderNameComesFromTheOptions) {
  DriverOptions o = options();
  o.sender = "left_driver";
  DriverApp app(lcm_, clock_, o);
  EXPECT_EQ(app.signer().sender(), "left_driver");
  app.run_once();
  scanner_.accept_and_read_request();
  scanner_.send(telegram(0, 0, 1000));
  pump(app, 3);
  ASSERT_EQ(rx_.scans.size(), 1u);
  EXPECT_EQ(rx_.scans[0].sender, "left_driver");
}

// A device profile's range limits replace the protocol's defaults (CoLa-A:
// the SICK near limit 0.05 m) in every scan.
TEST_F(DriverAppTest, ADevicesRangeLimitsAreTheScansLimits) {
  for (const bool with_profile : {false, true}) {
    SCOPED_TRACE(with_profile);
    DriverOptions o = options();
    if (with_profile) {
      o.range_min_m = 0.5;   // config/devices/lms1xx.yaml
      o.range_max_m = 20.0;
    }
    rx_.scans.clear();
    DriverApp app(lcm_, clock_, o);
    app.run_once();
    scanner_.accept_and_read_request();
    scanner_.send(telegram(0, 0, 1000));
    pump(app, 3);
    ASSERT_EQ(rx_.scans.size(), 1u);
    EXPECT_DOUBLE_EQ(rx_.scans[0].range_min_m, with_profile ? 0.5 : 0.05);
    if (with_profile) {
      EXPECT_DOUBLE_EQ(rx_.scans[0].range_max_m, 20.0);
    }
    app.stop();
    scanner_.drop_client();
  }
}

// The connection's error (naming host:port and the errno text) reaches HEALTH;
// the attempt is counted and retried after the initial backoff.
TEST_F(DriverAppTest, ARefusedConnectionIsCountedAndNamedInHealth) {
  int closed_port = 0;
  {
    common::TcpListener gone;
    ASSERT_TRUE(gone.listen("127.0.0.1", 0).ok());
    closed_port = gone.port();
  }
  DriverOptions o = options();
  o.port = closed_port;
  DriverApp app(lcm_, clock_, o);
  pump(app, 2);
  EXPECT_FALSE(app.connected());
  ASSERT_FALSE(rx_.health.empty());
  const auto& h = rx_.health.back();
  EXPECT_EQ(h.level, ssm::health_t::LEVEL_ERROR);
  EXPECT_EQ(metric(h, "connect_failures"), 1.0);  // the clock stood still: no second attempt yet
  EXPECT_EQ(metric(h, "connected"), 0.0);
  EXPECT_EQ(h.status_text, "disconnected for 0.0 s (127.0.0.1:" + std::to_string(closed_port) +
                               ": connect: Connection refused); retry in 0.1 s");
}

TEST_F(DriverAppTest, ASilentStreamIsLostAndRetried) {
  DriverApp app(lcm_, clock_, options());
  app.run_once();
  ASSERT_TRUE(app.connected());
  scanner_.accept_and_read_request();
  clock_.advance_us(1'000'000);  // exactly the stream timeout: not yet
  pump(app, 1);
  EXPECT_TRUE(app.connected());
  clock_.advance_us(1);
  pump(app, 1);
  EXPECT_FALSE(app.connected());
  ASSERT_FALSE(rx_.health.empty());
  const auto& h = rx_.health.back();  // published at once
  EXPECT_EQ(metric(h, "disconnects"), 1.0);
  EXPECT_EQ(h.status_text,
            "disconnected for 0.0 s (127.0.0.1:" + std::to_string(scanner_.port()) + ": no data for 1.0 s); retry in 0.1 s");
}

}  // namespace
}  // namespace ssm::scanner_driver
