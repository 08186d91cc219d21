// robot_bridge_sendcmd: publishes SSM_COMMAND messages, signed with a key file
// or unsigned. For operators (stop the robot from a terminal) and for tests
// (play the monitor, or an attacker). See robot_bridge/README.md.
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "ssm/common/clock.hpp"
#include "ssm/common/auth_config.hpp"
#include "ssm/common/command_codec.hpp"
#include "ssm/common/process.hpp"
#include "ssm/common/signed_channel.hpp"

int main(int argc, char** argv) {
  CLI::App app{"robot_bridge_sendcmd: publish STOP / SLOW / RESUME on SSM_COMMAND, signed (--key) or unsigned.\n"
               "Anyone may stop the robot; a RESUME or a higher limit is obeyed only when signed with the\n"
               "cell key under the configured monitor's sender name."};
  std::string op = "stop", sender = "operator", key_file, reason = "robot_bridge_sendcmd", channel = "SSM_COMMAND";
  double limit_m_s = 0.0, rate_hz = 0.0, duration_s = 0.0, age_s = 0.0;
  std::int64_t seq = -1;
  app.add_option("--op", op, "stop | slow | resume")->check(CLI::IsMember({"stop", "slow", "resume"}))->capture_default_str();
  app.add_option("--limit", limit_m_s, "SLOW: TCP speed cap, m/s (> 0)");
  app.add_option("--sender", sender, "sender name (a RESUME must carry the bridge's monitor_sender)")->capture_default_str();
  app.add_option("--key", key_file,
                 "key file to sign with (64 hex digits, owner-only: chmod 600); unsigned (all-zero tag) without it");
  app.add_option("--reason", reason, "reason text")->capture_default_str();
  app.add_option("--seq", seq, "first sequence number (default: the current time in us, so runs never reuse one)");
  app.add_option("--rate-hz", rate_hz, "repeat at this rate (default: send once)")->check(CLI::Range(0.0, 1000.0));
  app.add_option("--duration-s", duration_s, "with --rate-hz: stop after this long (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--age-s", age_s, "backdate utime by this much (to test the bridge's time window)");
  app.add_option("--channel", channel, "command channel")->capture_default_str();
  ssm::common::CommonOptions opts;
  ssm::common::add_common_options(app, opts);
  CLI11_PARSE(app, argc, argv);
  ssm::common::setup_logging("robot_bridge_sendcmd", opts.log_level);

  if (op == "slow" && !(limit_m_s > 0.0)) {
    spdlog::critical("--op slow needs --limit > 0");
    return 2;
  }
  std::optional<ssm::core::AuthKey> key;
  if (!key_file.empty()) {
    try {
      key = ssm::common::load_key_or_throw(key_file);
    } catch (const std::exception& e) {
      spdlog::critical("{}", e.what());
      return 2;
    }
  }
  lcm::LCM lcm(ssm::common::resolve_lcm_url(opts.lcm_url));
  if (!lcm.good()) {
    spdlog::critical("cannot open LCM");
    return 3;
  }
  ssm::common::install_signal_handlers();
  const ssm::common::SystemClock clock;

  ssm::core::CommandFields c;
  c.sender = sender;
  c.op = op == "resume" ? ssm::core::CommandOp::kResume
         : op == "slow" ? ssm::core::CommandOp::kSlow
                        : ssm::core::CommandOp::kStop;
  c.speed_limit_m_s = c.op == ssm::core::CommandOp::kSlow ? limit_m_s : 0.0;
  c.reason = reason;
  c.seq = seq >= 0 ? seq : clock.now_utime();
  // Signed: the signer numbers the messages from c.seq + 1 (as the monitor
  // does from its start-up time) and fills sent_utime.
  std::optional<ssm::common::MessageSigner> signer;
  if (key) signer.emplace(sender, *key, c.seq - 1);
  const ssm::core::TimeUs start_mono = clock.now_mono();
  const auto period = std::chrono::microseconds(rate_hz > 0 ? static_cast<long long>(1e6 / rate_hz) : 0);
  auto next = std::chrono::steady_clock::now();
  long long sent = 0;
  for (;;) {
    const ssm::core::TimeUs now_utime = clock.now_utime();
    c.utime = now_utime - ssm::core::s_to_us(age_s);
    ssm::ssm_command_t msg = ssm::common::encode_command(c);
    if (signer) {
      signer->publish(lcm, channel, msg, now_utime);
    } else {
      msg.sent_utime = now_utime;
      lcm.publish(channel, &msg);
    }
    ++sent;
    if (rate_hz <= 0 || ssm::common::shutdown_requested()) break;
    if (duration_s > 0 && ssm::core::us_to_s(clock.now_mono() - start_mono) + 1.0 / rate_hz > duration_s) break;
    ++c.seq;
    next += period;
    std::this_thread::sleep_until(next);
    if (ssm::common::shutdown_requested()) break;
  }
  // Machine-readable summary (tests read last_utime_us).
  std::printf("sent=%lld op=%s sender=%s signed=%d last_seq=%lld last_utime_us=%lld\n", sent, op.c_str(),
              sender.c_str(), key ? 1 : 0, static_cast<long long>(c.seq), static_cast<long long>(c.utime));
  return 0;
}
