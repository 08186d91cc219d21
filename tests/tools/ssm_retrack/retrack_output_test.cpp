// ssm_retrack's output path: every input event is in the output, unchanged
// and in order; the file is what logger::LogWriter (lcm::LogFile) would have
// written; two runs give byte-identical files (with processing_time_us
// zeroed), with or without the writer thread and whatever the batch size;
// receive-time jitter is tolerated, a real jump back is not; the fast scan
// decoder agrees with lcm-gen's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include <cstring>

#include "event_log_sink.hpp"
#include "log_stream.hpp"
#include "retrack.hpp"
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

template <class T>
void write(logger::LogWriter& w, const std::string& ch, TimeUs t, const T& m) {
  std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  w.write(ch, t, b.data(), b.size());
}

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

TEST(RetrackOutput, EveryInputEventInOrderAndTheFileIsWhatLogWriterWrites) {
  const fs::path dir = scratch("copy");
  write_log(dir / "in.lcm");
  const auto st = tools::run_retrack(options(dir, "out.lcm"));
  const logger::LogReader in(dir / "in.lcm"), out(dir / "out.lcm");
  EXPECT_EQ(st.events_replaced, 2 * 75);
  EXPECT_EQ(st.track_lists, 75);
  EXPECT_EQ(st.occlusion_maps, 75);
  ASSERT_EQ(out.size(), in.size() - 2 * 75 + 2 * 75);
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
  // Rewriting the output event by event through LogWriter gives the same bytes.
  {
    logger::LogWriter w(dir / "rewritten.lcm");
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto e = out.event(i);
      w.write(std::string(e.channel), e.utime, e.data, e.size);
    }
  }
  EXPECT_EQ(bytes_of(dir / "rewritten.lcm"), bytes_of(dir / "out.lcm"));
}

TEST(RetrackOutput, ByteIdenticalAcrossRunsThreadsAndBatchSizes) {
  const fs::path dir = scratch("det");
  write_log(dir / "in.lcm");
  tools::run_retrack(options(dir, "a.lcm"));
  tools::run_retrack(options(dir, "b.lcm"));
  auto threaded = options(dir, "c.lcm");
  threaded.writer_thread = true;
  tools::run_retrack(threaded);
  auto occl = options(dir, "d.lcm");
  occl.config.pipeline.occlusion_every_n_frames = 3;
  tools::run_retrack(occl);
  occl.out = dir / "e.lcm";
  occl.writer_thread = true;
  tools::run_retrack(occl);
  const std::string a = bytes_of(dir / "a.lcm");
  EXPECT_GT(a.size(), 0u);
  EXPECT_EQ(a, bytes_of(dir / "b.lcm"));
  EXPECT_EQ(a, bytes_of(dir / "c.lcm"));
  EXPECT_EQ(bytes_of(dir / "d.lcm"), bytes_of(dir / "e.lcm"));
  EXPECT_NE(a, bytes_of(dir / "d.lcm"));   // occlusion maps every 3rd frame only

  // The sink alone: tiny batches and a queue of one (the producer waits for
  // the writer all the time) give the same file as one big batch.
  const logger::LogReader in(dir / "a.lcm");
  for (const bool thread : {true, false}) {
    tools::EventLogSink::Options so;
    so.writer_thread = thread;
    so.batch_bytes = 100;
    so.max_queued_batches = 1;
    const fs::path f = dir / (thread ? "sink_t.lcm" : "sink_s.lcm");
    tools::EventLogSink s(f, so);
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto e = in.event(i);
      if (e.channel == "GROUND_TRUTH") {   // re-encoded: the same bytes
        ssm::ground_truth_t g;
        ASSERT_GE(g.decode(e.data, 0, static_cast<int>(e.size)), 0);
        s.write_message(e.channel, e.utime, g);
      } else {
        s.copy(e.channel, e.utime, e.data - e.channel.size(), e.size);
      }
    }
    s.finish();
    EXPECT_EQ(s.events(), in.size());
    EXPECT_EQ(s.bytes(), in.file_bytes());
    EXPECT_EQ(bytes_of(f), a) << (thread ? "writer thread" : "single thread");
  }
  EXPECT_THROW(tools::EventLogSink(dir / "a.lcm"), logger::WriteError);   // never overwrites
}

TEST(RetrackOutput, ReceiveTimeJitterIsToleratedAJumpBackIsNot) {
  const fs::path dir = scratch("jitter");
  write_log(dir / "in.lcm", 9);
  const auto st = tools::run_retrack(options(dir, "out.lcm"));
  EXPECT_EQ(st.time_backsteps, 38);   // k = 0, 80, ..., 2960
  EXPECT_EQ(st.max_backstep_us, 9);
  EXPECT_EQ(st.track_lists, 75);
  EXPECT_EQ(st.degraded + st.faults, 0);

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

namespace {

// LogStream against LogReader: the same events with the smallest chunks
// (events cross chunk boundaries, one is larger than a chunk), the same
// errors for corrupt files, a cut-off last event ignored.
TEST(LogStream, SameEventsAsLogReaderAcrossChunksAndTheSameChecks) {
  const fs::path dir = scratch("stream");
  {
    logger::LogWriter w(dir / "in.lcm");
    std::vector<uint8_t> big(10000);
    for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<uint8_t>(i);
    for (int k = 0; k < 300; ++k)
      w.write(k % 3 ? "A" : "CHANNEL_B", kT0 + k, big.data(), k == 150 ? big.size() : static_cast<std::size_t>(k * 7 % 900));
  }
  const logger::LogReader ref(dir / "in.lcm");
  std::size_t chunks = 0;
  tools::LogStream s(dir / "in.lcm", {}, 4096);
  s.set_hooks({[] { return tools::LogStream::Chunk{}; }, [&](tools::LogStream::Chunk&&) { ++chunks; }});
  tools::StreamEvent ev;
  std::size_t i = 0;
  while (s.next(ev)) {
    ASSERT_LT(i, ref.size());
    const auto r = ref.event(i++);
    EXPECT_EQ(ev.channel, r.channel);
    EXPECT_EQ(ev.utime, r.utime);
    EXPECT_EQ(ev.offset, r.offset);
    ASSERT_EQ(ev.size, r.size);
    EXPECT_EQ(0, std::memcmp(ev.data, r.data, r.size)) << i;
    EXPECT_EQ(s.channels()[ev.channel_id], r.channel);
  }
  EXPECT_EQ(i, ref.size());
  EXPECT_EQ(s.bytes_read(), ref.file_bytes());
  EXPECT_EQ(s.tail_bytes(), 0u);
  EXPECT_GT(chunks, ref.file_bytes() / 10000);

  // Cut mid-event: the whole events are read, the tail is counted.
  const std::string all = bytes_of(dir / "in.lcm");
  const auto cut_at = static_cast<std::size_t>(ref.event(200).offset + 30);
  std::ofstream(dir / "cut.lcm", std::ios::binary) << all.substr(0, cut_at);
  tools::LogStream c(dir / "cut.lcm", {}, 4096);
  std::size_t n = 0;
  while (c.next(ev)) ++n;
  EXPECT_EQ(n, 200u);
  EXPECT_EQ(c.tail_bytes(), 30u);

  // Garbage in the middle and a file that is no log: LogReader's error.
  std::string bad = all;
  bad[static_cast<std::size_t>(ref.event(100).offset)] ^= 0x55;
  std::ofstream(dir / "bad.lcm", std::ios::binary) << bad;
  std::ofstream(dir / "text.lcm", std::ios::binary) << "hello";
  for (const char* f : {"bad.lcm", "text.lcm"}) {
    std::string want, got;
    try {
      logger::LogReader r(dir / f);
    } catch (const logger::LogError& e) {
      want = e.what();
    }
    try {
      tools::LogStream x(dir / f, {}, 4096);
      while (x.next(ev)) {
      }
    } catch (const logger::LogError& e) {
      got = e.what();
    }
    EXPECT_FALSE(want.empty()) << f;
    EXPECT_EQ(got, want) << f;
  }
  EXPECT_THROW(tools::LogStream(dir / "missing.lcm"), logger::LogError);
}

}  // namespace
