// ssm_retrack's output path: every input event is in the output, unchanged
// and in order; the file is what lcm::LogFile would have written; two runs
// give byte-identical files (with processing_time_us zeroed); receive-time
// jitter is tolerated, a real jump back is not; a cut-off log is re-tracked,
// a corrupt one refused; undecodable scans are counted; the fast scan decoder
// agrees with lcm-gen's.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "retrack.hpp"
#include "retrack_test_log.hpp"
#include "scan_decode.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/logger/log_reader.hpp"
#include "ssm/logger/log_writer.hpp"
#include "tracker/tracker_test_util.hpp"

namespace {

using namespace ssm;
namespace fs = std::filesystem;
using core::TimeUs;

constexpr TimeUs kT0 = 1'700'000'000'000'000;

fs::path scratch(const std::string& name) { return test::scratch_dir("ssm_retrack_out_test", name); }

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using test::write;

// 3 s: empty cell for 0.5 s, then a person walking; other channels at their
// trial rates (ROBOT_STATE 125 Hz, GROUND_TRUTH 100 Hz, an unknown payload),
// stale TRACKS and OCCLUSION to replace. `jitter_us` > 0 puts ROBOT_STATE
// that much before the preceding event now and then, as the trial logger does.
void write_log(const fs::path& file, TimeUs jitter_us = 0) {
  const auto cfg = test::nist_config();
  logger::LogWriter w(file);
  int k = 0;
  for (TimeUs t = kT0; t < kT0 + 3'000'000; t += 1000, ++k) {
    const double ts = static_cast<double>(t - kT0) * 1e-6;
    if (k % 10 == 0) {
      ssm::ground_truth_t g{};
      g.utime = t;
      g.min_distance_m = -1;
      g.contact_human_id = -1;
      write(w, "GROUND_TRUTH", t, g);
    }
    if (k % 8 == 0) {
      const uint8_t junk[5] = {1, 2, 3, 4, static_cast<uint8_t>(k)};
      w.write("ROBOT_STATE", jitter_us > 0 && k % 80 == 0 ? t - jitter_us : t, junk, sizeof junk);
    }
    if (k % 40 == 0) {
      core::SynthScene people;
      if (ts >= 0.5) core::add_person(people, {-1.5 + 0.5 * (ts - 0.5), 2.0}, 0.0);
      for (const auto& s : cfg.cell.scanners)
        write(w, "SCAN_" + s.id, t, test::scan_msg(cfg.cell, s, people, t - 2000, k / 40));
      ssm::track_list_t old{};
      old.utime = t;
      old.tracker_name = "stale";
      write(w, "TRACKS", t, old);
      w.write("OCCLUSION", t, "x", 1);
    }
  }
}

tools::RetrackOptions options(const fs::path& dir, const std::string& out) {
  tools::RetrackOptions o;
  o.config = test::nist_config();
  o.log = dir / "in.lcm";
  o.out = dir / out;
  o.background_frames = 10;
  o.zero_processing_time = true;
  return o;
}

TEST(RetrackOutput, EveryInputEventInOrderAndTheFileIsWhatLcmLogFileWrites) {
  const fs::path dir = scratch("copy");
  write_log(dir / "in.lcm");
  const auto st = tools::run_retrack(options(dir, "out.lcm"));
  const logger::LogReader in(dir / "in.lcm"), out(dir / "out.lcm");
  // The log's 75 old TRACKS and OCCLUSION are replaced by a list and a map per
  // scan: 75 instants x 2 scanners.
  EXPECT_EQ(st.events_replaced, 2 * 75);
  EXPECT_EQ(st.track_lists, 150);
  EXPECT_EQ(st.occlusion_maps, 150);
  ASSERT_EQ(out.size(), in.size() - 2 * 75 + 2 * 150);
  std::size_t j = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto a = in.event(i);
    if (a.channel == "TRACKS" || a.channel == "OCCLUSION") continue;
    while (j < out.size() && (out.event(j).channel == "TRACKS" || out.event(j).channel == "OCCLUSION")) ++j;
    ASSERT_LT(j, out.size()) << "input event " << i << " missing";
    const auto b = out.event(j++);
    ASSERT_EQ(a.channel, b.channel) << i;
    ASSERT_EQ(a.utime, b.utime) << i;
    ASSERT_EQ(std::string_view(reinterpret_cast<const char*>(a.data), a.size),
              std::string_view(reinterpret_cast<const char*>(b.data), b.size)) << i;
  }
  // New lists carry the new tracker's name; event numbers count from 0 as lcm::LogFile's.
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto e = out.event(i);
    EXPECT_EQ(e.eventnum, static_cast<int64_t>(i));
    if (e.channel != "TRACKS") continue;
    ssm::track_list_t m;
    ASSERT_GE(m.decode(e.data, 0, static_cast<int>(e.size)), 0);
    EXPECT_EQ(m.tracker_name, "legs");
    EXPECT_EQ(m.processing_time_us, 0);
  }
  // Rewriting the output event by event through LCM's own writer gives the same bytes.
  {
    lcm::LogFile w((dir / "rewritten.lcm").string(), "w");
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto e = out.event(i);
      lcm::LogEvent le;
      le.eventnum = 0;
      le.timestamp = e.utime;
      le.channel = std::string(e.channel);
      le.datalen = static_cast<int32_t>(e.size);
      le.data = const_cast<uint8_t*>(e.data);
      ASSERT_EQ(w.writeEvent(&le), 0);
    }
  }
  EXPECT_EQ(bytes_of(dir / "rewritten.lcm"), bytes_of(dir / "out.lcm"));
}

TEST(RetrackOutput, ByteIdenticalAcrossRuns) {
  const fs::path dir = scratch("det");
  write_log(dir / "in.lcm");
  tools::run_retrack(options(dir, "a.lcm"));
  tools::run_retrack(options(dir, "b.lcm"));
  auto occl = options(dir, "d.lcm");
  occl.config.pipeline.occlusion_every_n_frames = 3;
  tools::run_retrack(occl);
  occl.out = dir / "e.lcm";
  tools::run_retrack(occl);
  const std::string a = bytes_of(dir / "a.lcm");
  EXPECT_GT(a.size(), 0u);
  EXPECT_EQ(a, bytes_of(dir / "b.lcm"));
  EXPECT_EQ(bytes_of(dir / "d.lcm"), bytes_of(dir / "e.lcm"));
  EXPECT_NE(a, bytes_of(dir / "d.lcm"));   // occlusion maps every 3rd frame only
}

TEST(RetrackOutput, ReceiveTimeJitterIsToleratedAJumpBackIsNot) {
  const fs::path dir = scratch("jitter");
  write_log(dir / "in.lcm", 9);
  const auto st = tools::run_retrack(options(dir, "out.lcm"));
  EXPECT_EQ(st.time_backsteps, 38);   // k = 0, 80, ..., 2960
  EXPECT_EQ(st.max_backstep_us, 9);
  EXPECT_EQ(st.track_lists, 150);
  // Only the first three lists are DEGRADED: a scanner's scan is held in the
  // other's frames once its period is known, from its second scan (lists 0-2:
  // right never seen, then each one's period not known yet).
  EXPECT_EQ(st.degraded, 3);
  EXPECT_EQ(st.faults, 0);

  const fs::path dir2 = scratch("jump");
  write_log(dir2 / "in.lcm", tools::kMaxTimeBackstepUs + 1);
  try {
    tools::run_retrack(options(dir2, "out.lcm"));
    FAIL() << "a jump back was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("earlier than the one before"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir2 / "out.lcm"));   // the half-written output is removed
}

TEST(RetrackOutput, ACutOffLogIsReTrackedToItsLastWholeEventACorruptOneIsRefused) {
  const fs::path dir = scratch("cut");
  write_log(dir / "in.lcm");
  const std::string all = bytes_of(dir / "in.lcm");
  const logger::LogReader in(dir / "in.lcm");
  // A logger killed while writing the last event.
  std::ofstream(dir / "cut.lcm", std::ios::binary) << all.substr(0, in.event(in.size() - 1).offset + 10);
  auto o = options(dir, "from_cut.lcm");
  o.log = dir / "cut.lcm";
  const auto st = tools::run_retrack(o);
  EXPECT_EQ(st.events_in, static_cast<std::int64_t>(in.size()) - 1);
  EXPECT_EQ(st.input_tail_bytes, 10u);
  EXPECT_EQ(st.track_lists, 150);

  // A bad magic after the background's scans: the reader's error, no output left behind.
  std::string bad = all;
  const uint64_t at = in.event(500).offset;
  bad[at] = static_cast<char>(bad[at] ^ 0x55);
  std::ofstream(dir / "bad.lcm", std::ios::binary) << bad;
  o.log = dir / "bad.lcm";
  o.out = dir / "from_bad.lcm";
  try {
    tools::run_retrack(o);
    FAIL() << "a corrupt log was re-tracked";
  } catch (const logger::LogError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bad.lcm").string() + ": bad event magic 0xb8a1da01 at byte offset " +
                                         std::to_string(at) + " (corrupt event after 500 good events)");
  }
  EXPECT_FALSE(fs::exists(dir / "from_bad.lcm"));
}

// A scan that does not decode is counted and copied, never fatal: a cut-off
// payload and a negative array length (lcm-gen's decode would throw).
TEST(RetrackOutput, UndecodableScansAreCountedAndCopied) {
  const fs::path dir = scratch("undecodable");
  write_log(dir / "in.lcm");
  const logger::LogReader in(dir / "in.lcm");
  std::vector<std::string> bad;   // payloads as written, by event
  {
    logger::LogWriter w(dir / "bad.lcm");
    int scans = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto e = in.event(i);
      std::vector<uint8_t> p(e.data, e.data + e.size);
      if (e.channel.starts_with("SCAN_") && ++scans % 50 == 0) {
        if (scans == 50) {
          p.resize(p.size() / 2);
        } else {
          // nintensities (0 here) sits just before the trailer: sender
          // (int32 length + bytes + NUL), sender_seq, sent_utime, auth_tag[32].
          ssm::laser_scan_t m;
          ASSERT_GE(m.decode(e.data, 0, static_cast<int>(e.size)), 0);
          ASSERT_EQ(m.nintensities, 0);
          const std::size_t trailer = 4 + m.sender.size() + 1 + 8 + 8 + 32;
          for (std::size_t k = 0; k < 4; ++k) p[p.size() - trailer - 4 + k] = 0xff;
        }
        bad.emplace_back(p.begin(), p.end());
      }
      w.write(e.channel, e.utime, p.data(), p.size());
    }
  }
  ASSERT_EQ(bad.size(), 3u);   // scans 50, 100, 150 of 150
  auto o = options(dir, "out.lcm");
  o.log = dir / "bad.lcm";
  const auto st = tools::run_retrack(o);
  EXPECT_EQ(st.scans, 150);
  EXPECT_EQ(st.scan_decode_errors, 3);
  // The undecodable payloads are in the output as they were.
  const logger::LogReader out(dir / "out.lcm");
  std::size_t found = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto e = out.event(i);
    const std::string p(reinterpret_cast<const char*>(e.data), e.size);
    for (const auto& b : bad) found += p == b;
  }
  EXPECT_EQ(found, 3u);
}

TEST(ScanDecode, AgreesWithLcmGenAndRejectsWhatItRejects) {
  const auto cfg = test::nist_config();
  core::SynthScene people;
  core::add_person(people, {0.5, 1.0}, 0.0);
  ssm::laser_scan_t m = test::scan_msg(cfg.cell, cfg.cell.scanners[0], people, kT0, 7);
  m.nintensities = 3;
  m.intensities = {1.5f, -2.0f, 1e30f};
  m.ranges_m[5] = std::numeric_limits<float>::quiet_NaN();
  std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  ASSERT_EQ(m.encode(b.data(), 0, static_cast<int>(b.size())), static_cast<int>(b.size()));

  ssm::laser_scan_t ref, fast;
  ASSERT_EQ(ref.decode(b.data(), 0, static_cast<int>(b.size())), static_cast<int>(b.size()));
  ASSERT_EQ(tools::decode_scan(b.data(), b.size(), fast), static_cast<int>(b.size()));
  // Encoded again, both are the original bytes (NaN payloads included).
  std::vector<uint8_t> rb(b.size()), fb(b.size());
  ref.encode(rb.data(), 0, static_cast<int>(rb.size()));
  fast.encode(fb.data(), 0, static_cast<int>(fb.size()));
  EXPECT_EQ(fb, b);
  EXPECT_EQ(rb, b);
  EXPECT_EQ(fast.scanner_id, m.scanner_id);
  EXPECT_EQ(fast.seq, 7);
  EXPECT_EQ(fast.utime, kT0);

  // Every truncation fails, as lcm-gen's does.
  for (std::size_t n = 0; n < b.size(); n += (n < 200 ? 1 : 97)) {
    ssm::laser_scan_t x;
    EXPECT_LT(ref.decode(b.data(), 0, static_cast<int>(n)), 0) << n;
    EXPECT_EQ(tools::decode_scan(b.data(), n, x), -1) << n;
  }
  // Another type's hash, a negative array length.
  auto other = b;
  other[0] ^= 1;
  EXPECT_EQ(tools::decode_scan(other.data(), other.size(), fast), -1);
  ssm::laser_scan_t neg = m;
  neg.nintensities = 0;
  neg.intensities.clear();
  std::vector<uint8_t> nb(static_cast<std::size_t>(neg.getEncodedSize()));
  neg.encode(nb.data(), 0, static_cast<int>(nb.size()));
  // nintensities (= -1) sits just before the trailer: sender (int32 length + bytes + NUL),
  // sender_seq, sent_utime, auth_tag[32].
  const std::size_t trailer = 4 + neg.sender.size() + 1 + 8 + 8 + 32;
  for (std::size_t i = 0; i < 4; ++i) nb[nb.size() - trailer - 4 + i] = 0xff;
  EXPECT_EQ(tools::decode_scan(nb.data(), nb.size(), fast), -1);
}

}  // namespace
