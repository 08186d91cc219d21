#include "ssm/core/devices/scanner_session.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "devices/session_test_util.hpp"
#include "devices/cola_test_util.hpp"
#include "ssm/core/devices/cola_a.hpp"

namespace ssm::core {
namespace {

using Session = ScannerSession;
using State = ScannerSession::State;

constexpr TimeUs kT0 = 5'000'000;                    // monotonic clock, arbitrary origin
constexpr DurationUs kEpochMinusMono = 1'700'000'000'000'000;

ScannerSessionConfig config() {
  ScannerSessionConfig c;
  c.endpoint = "127.0.0.1:2111";
  return c;  // 0.1 s initial backoff, 2 s ceiling, 1 s stream timeout, 100 ppm
}

// A 3-beam scan k (ranges 1000 + k mm), measured at device time scan_us, sent at tx_us, 25 Hz.
std::string telegram(std::uint32_t k, std::uint32_t scan_us, std::uint32_t tx_us) {
  return test::scan_telegram(k, scan_us, tx_us, 3);
}

std::vector<StampedScan> scans_of(const Session::Actions& actions) {
  std::vector<StampedScan> out;
  for (const auto& p : test::actions_of<Session::PublishScan>(actions)) out.push_back(p.scan);
  return out;
}
bool connects(const Session::Actions& a) { return a.size() == 1 && std::holds_alternative<Session::Connect>(a[0]); }

Session::Actions bytes(Session& s, const std::string& b, TimeUs arrival_mono) {
  return s.on_bytes(b, arrival_mono, arrival_mono + kEpochMinusMono);
}

// Connected at kT0.
Session streaming_session() {
  Session s(config(), kT0);
  EXPECT_TRUE(connects(s.tick(kT0)));
  s.on_connected(kT0);
  return s;
}

TEST(ScannerSession, TheFirstAttemptIsDueAtOnceAndAConnectionAsksForScans) {
  Session s(config(), kT0);
  EXPECT_EQ(s.state(), State::kWaiting);
  EXPECT_TRUE(connects(s.tick(kT0)));
  EXPECT_EQ(s.state(), State::kConnecting);
  EXPECT_TRUE(s.tick(kT0 + 10'000'000).empty());  // connecting: the connection's own timeout rules
  const auto a = s.on_connected(kT0 + 1000);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(std::get<Session::Send>(a[0]).bytes, "\x02sEN LMDscandata 1\x03");
  EXPECT_EQ(std::get<Session::Log>(a[1]).text, "127.0.0.1:2111: connected, speaking cola-a");
  EXPECT_TRUE(s.streaming());
  EXPECT_EQ(s.counters().reconnects, 0u);
  EXPECT_EQ(s.stop_request(), "\x02sEN LMDscandata 0\x03");
}

TEST(ScannerSession, FailedAttemptsBackOffExponentiallyUpToTheCeilingAndLogOnce) {
  Session s(config(), kT0);
  const std::string refused = "127.0.0.1:2111: connect: Connection refused";
  // 0.1, 0.2, 0.4, 0.8, 1.6, then the 2 s ceiling.
  const std::vector<DurationUs> delays{100'000, 200'000, 400'000, 800'000, 1'600'000, 2'000'000, 2'000'000};
  TimeUs t = kT0;
  std::size_t logs = 0;
  for (std::size_t i = 0; i < delays.size(); ++i) {
    ASSERT_TRUE(connects(s.tick(t))) << "attempt " << i;
    const auto a = s.on_disconnected(i == 4 ? "127.0.0.1:2111: connect timed out after 500 ms" : refused, t);
    EXPECT_EQ(s.next_attempt_mono_us(), t + delays[i]);
    EXPECT_EQ(s.state(), State::kWaiting);
    EXPECT_TRUE(test::actions_of<Session::Disconnect>(a).empty()) << "nothing to close: it never opened";
    logs += a.size();
    if (i == 0) {
      EXPECT_EQ(std::get<Session::Log>(a.at(0)).text, refused + " (retry in 0.1 s)");
    }
    EXPECT_TRUE(s.tick(t + delays[i] - 1).empty());
    t += delays[i];
  }
  // Logged: the first, the timeout (a change), and refused again after it.
  EXPECT_EQ(logs, 3u);
  EXPECT_EQ(s.counters().connect_failures, delays.size());
  EXPECT_EQ(s.last_error(), refused);
  EXPECT_EQ(s.disconnected_since_mono_us(), kT0);  // never connected
}

TEST(ScannerSession, ALostConnectionIsRetriedAfterTheInitialDelay) {
  Session s(config(), kT0);
  TimeUs t = kT0;
  for (int i = 0; i < 4; ++i) {  // backed off to 1.6 s
    ASSERT_TRUE(connects(s.tick(t)));
    s.on_disconnected("refused", t);
    t = s.next_attempt_mono_us();
  }
  ASSERT_TRUE(connects(s.tick(t)));
  s.on_connected(t);
  EXPECT_TRUE(s.last_error().empty());
  const TimeUs lost = t + 300'000;
  const auto a = s.on_disconnected("127.0.0.1:2111: closed by the peer", lost);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(std::get<Session::Log>(a[0]).text, "connection lost: 127.0.0.1:2111: closed by the peer");
  EXPECT_EQ(std::get<Session::Disconnect>(a[1]).reason, "127.0.0.1:2111: closed by the peer");
  EXPECT_EQ(s.state(), State::kWaiting);
  EXPECT_EQ(s.disconnected_since_mono_us(), lost);
  EXPECT_EQ(s.next_attempt_mono_us(), lost + 100'000);
  EXPECT_EQ(s.counters().disconnects, 1u);
  // Failing again from there: 0.2 s, not on from 3.2 s.
  ASSERT_TRUE(connects(s.tick(lost + 100'000)));
  s.on_disconnected("refused", lost + 100'000);
  EXPECT_EQ(s.next_attempt_mono_us(), lost + 300'000);
  ASSERT_TRUE(connects(s.tick(lost + 300'000)));
  const auto up = s.on_connected(lost + 300'000);
  EXPECT_EQ(std::get<Session::Log>(up.at(1)).text,
            "127.0.0.1:2111: connected, speaking cola-a (after 0.30 s down)");
  EXPECT_EQ(s.counters().reconnects, 1u);
}

TEST(ScannerSession, ASilentStreamIsLostAfterTheTimeout) {
  Session s = streaming_session();
  bytes(s, "\x02sEA LMDscandata 1\x03", kT0 + 500'000);
  EXPECT_TRUE(s.tick(kT0 + 1'500'000).empty());  // exactly the timeout: not yet
  const auto a = s.tick(kT0 + 1'500'001);
  ASSERT_EQ(test::actions_of<Session::Disconnect>(a).size(), 1u);
  EXPECT_EQ(test::actions_of<Session::Disconnect>(a)[0].reason, "127.0.0.1:2111: no data for 1.0 s");
  EXPECT_EQ(s.state(), State::kWaiting);
  EXPECT_EQ(s.counters().disconnects, 1u);
  EXPECT_EQ(s.next_attempt_mono_us(), kT0 + 1'600'001);
  EXPECT_TRUE(connects(s.tick(kT0 + 1'600'001)));
}

// Transport delays (arrival - transmission) 5, 2, 9, 3 ms: the offset is the
// running minimum, allowed to rise by 100 ppm of device time (4 us per 40 ms
// scan): 5000, 2000, 2004, 2008 us above the monotonic origin; the stamp is
// measurement time + offset + (epoch - monotonic).
TEST(ScannerSession, StampsScansWithTheMinimumOffsetOnTheEpochClock) {
  Session s = streaming_session();
  const std::vector<DurationUs> delays{5000, 2000, 9000, 3000};
  const std::vector<DurationUs> offsets{5000, 2000, 2004, 2008};
  for (std::uint32_t k = 0; k < delays.size(); ++k) {
    const std::uint32_t scan_us = 1'000'000 + 40'000 * k, tx_us = scan_us + 200'000;
    const TimeUs arrival_mono = kT0 + tx_us + delays[k];
    const std::string t = telegram(k, scan_us, tx_us);
    EXPECT_TRUE(bytes(s, t.substr(0, 40), arrival_mono - 100).empty()) << "a partial telegram came out";
    const auto scans = scans_of(bytes(s, t.substr(40), arrival_mono));
    ASSERT_EQ(scans.size(), 1u);
    EXPECT_EQ(scans[0].host_utime, kEpochMinusMono + kT0 + scan_us + offsets[k]) << "scan " << k;
    EXPECT_EQ(scans[0].device_us, scan_us);
    EXPECT_EQ(scans[0].scan.scan_counter, k);
    EXPECT_EQ(scans[0].gap_s, 0.0);
  }
  EXPECT_EQ(s.clock_offset().offset_us(), kT0 + 2008);
  EXPECT_EQ(s.clock_offset_us(), kEpochMinusMono + kT0 + 2008);
  EXPECT_EQ(s.counters().scans, 4u);
  EXPECT_EQ(s.counters().seq_gaps, 0u);
  EXPECT_DOUBLE_EQ(s.period_s(), 0.04);
}

TEST(ScannerSession, CountsSkippedScanCountersAndArrivalGaps) {
  Session s = streaming_session();
  EXPECT_EQ(s.scan_age_s(kT0), -1.0);
  // Counters 0, 1, 3 (one skipped); arrivals 40 ms apart, then 150 ms (> 2.5 x 40 ms).
  const std::vector<std::uint32_t> counters{0, 1, 3};
  const std::vector<TimeUs> arrivals{kT0 + 10'000, kT0 + 50'000, kT0 + 200'000};
  Session::Actions a;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto scan_us = static_cast<std::uint32_t>(40'000 * counters[i]);
    for (auto& x : bytes(s, telegram(counters[i], scan_us, scan_us + 1000), arrivals[i])) a.push_back(std::move(x));
  }
  const auto scans = scans_of(a);
  ASSERT_EQ(scans.size(), 3u);
  EXPECT_EQ(scans[1].gap_s, 0.0);
  EXPECT_DOUBLE_EQ(scans[2].gap_s, 0.15);
  const auto logs = test::actions_of<Session::Log>(a);
  ASSERT_EQ(logs.size(), 1u);
  EXPECT_EQ(logs[0].text, "127.0.0.1:2111: scans resumed after a 0.150 s gap");
  EXPECT_EQ(s.counters().seq_gaps, 1u);
  EXPECT_EQ(s.counters().scan_gaps, 1u);
  EXPECT_DOUBLE_EQ(s.counters().last_gap_s, 0.15);
  EXPECT_DOUBLE_EQ(s.counters().max_gap_s, 0.15);
  EXPECT_DOUBLE_EQ(s.scan_age_s(kT0 + 250'000), 0.05);
}

TEST(ScannerSession, BadInputIsCountedAndLoggedUnderARateLimitKey) {
  Session s = streaming_session();
  std::string bad = telegram(1, 40'000, 41'000);
  bad.replace(bad.find("DIST1"), 5, "DIST1 ZZ");  // non-hex scale
  const auto a = bytes(s, cola::frame("sEA LMDscandata 1") + bad + telegram(2, 80'000, 81'000) + cola::frame("sFA 1"),
                       kT0 + 1000);
  ASSERT_EQ(a.size(), 4u);  // in stream order
  const auto& answer = std::get<Session::Log>(a[0]);
  EXPECT_EQ(answer.level, Session::LogLevel::kDebug);
  EXPECT_EQ(answer.text, "127.0.0.1:2111: answer 'sEA LMDscandata 1'");
  const auto& malformed = std::get<Session::Log>(a[1]);
  EXPECT_EQ(malformed.key, "malformed");
  EXPECT_EQ(malformed.level, Session::LogLevel::kWarn);
  EXPECT_EQ(malformed.text.rfind("127.0.0.1:2111: malformed telegram skipped (1 so far): ", 0), 0u) << malformed.text;
  EXPECT_EQ(std::get<Session::PublishScan>(a[2]).scan.scan.scan_counter, 2u);
  const auto& device_error = std::get<Session::Log>(a[3]);
  EXPECT_EQ(device_error.key, "device_error");
  EXPECT_EQ(device_error.text, "127.0.0.1:2111: device error answer 'sFA 1'");
  EXPECT_EQ(s.stream_counters().malformed, 1u);
  EXPECT_EQ(s.stream_counters().device_errors, 1u);
}

// A new connection may be a restarted device: half a telegram from the old
// connection is dropped, and its clock (starting over near 0) is mapped afresh
// rather than counted as a device-clock restart.
TEST(ScannerSession, ANewConnectionStartsTheStreamAndTheClockOver) {
  Session s = streaming_session();
  bytes(s, telegram(0, 5'000'000, 5'001'000), kT0 + 10'000);
  const std::string half = telegram(1, 5'040'000, 5'041'000);
  bytes(s, half.substr(0, 30), kT0 + 50'000);
  s.on_disconnected("127.0.0.1:2111: closed by the peer", kT0 + 60'000);
  ASSERT_TRUE(connects(s.tick(kT0 + 160'000)));
  s.on_connected(kT0 + 160'000);
  EXPECT_TRUE(scans_of(bytes(s, half.substr(30), kT0 + 170'000)).empty())
      << "the old connection's half telegram was completed";
  // The restarted device: 1000 us since start-up, sent 500 us later, arriving 2 ms after that.
  const auto scans = scans_of(bytes(s, telegram(0, 1000, 1500), kT0 + 200'000));
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].device_us, 1000);
  EXPECT_EQ(scans[0].host_utime, kEpochMinusMono + kT0 + 200'000 - 500);
  EXPECT_EQ(s.clock_resets(), 0);
  EXPECT_EQ(s.counters().seq_gaps, 0u);  // counter 0 after a reconnect is not a skip
}

}  // namespace
}  // namespace ssm::core
