// ssm_import rosbag: a bag built here (one uncompressed and one bz2 chunk, a
// LaserScan, a leg_tracker/Person and an odometry topic) imported and every
// mapped field checked against hand-derived values; bad bags (cut at record
// boundaries and inside records, wrong version, lz4, garbage) refused with
// the file and byte offset and no output file.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "common/auth_test_util.hpp"
#include "bag_builder.hpp"
#include "import.hpp"
#include "ssm/common/signed_channel.hpp"
#include "ssm/ground_truth_t.hpp"
#include "ssm/laser_scan_t.hpp"

namespace ssm::tools::rosbag {
namespace {

namespace fs = std::filesystem;
using test::bag::BagBuilder;
using test::bag::Bytes;
using test::bag::Conn;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr std::uint64_t kMs = 1'000'000;   // ns
constexpr std::uint64_t kT0 = 100'000 * kMs;   // 100 s after the epoch

const Conn kScanConn{0, "/robot/front_scan", kLaserScanType, kLaserScanMd5, "Header header\n..."};
const Conn kPersonConn{1, "/ground_truth_people_tracks", kPersonType, "b3f7b0e7a8ce4cd2f8d2c4f4b6b0a5b3",
                       "geometry_msgs/Pose pose\nuint32 id\n"};
const Conn kOdomConn{2, "/odom", kOdometryType, kOdometryMd5, "Header header\n..."};
const Conn kTfConn{3, "/tf", kTfType, kTfMd5, "geometry_msgs/TransformStamped[] transforms\n..."};

struct Built {
  Bytes bytes;
  std::uint64_t chunk2_at = 0;   // offset of the second chunk (the first record after chunk 1's index)
  std::uint64_t index_at = 0;    // index_pos
};

// Chunk 1 (none): odometry at 100.000 s, a scan recorded at 100.050 s (stamp
// 100.000 s), two people at 100.060 s. Chunk 2 (`second`): a scan at 100.150 s
// (stamp 100.100 s), then a person recorded EARLIER (100.140 s), odometry at 100.200 s.
Built build(BagBuilder::Compression second = BagBuilder::Compression::kBz2) {
  namespace b = test::bag;
  BagBuilder bb;
  bb.begin_chunk(BagBuilder::Compression::kNone);
  bb.message(kOdomConn, kT0, b::odometry(kT0, 0.0, 0.0, 0.0, 1.0));
  bb.message(kTfConn, kT0, b::tf_message({{"/base_link", "wheel", 9, 9}, {"base_link", "laser", 0.5, 0.1}}));
  b::Scan a;
  a.seq = 7;
  a.stamp_ns = kT0;
  a.angle_min = -1.5f;
  a.angle_max = 1.0f;
  a.angle_increment = 0.5f;
  a.time_increment = 0.001f;
  a.scan_time = 0.1f;
  a.range_min = 0.02f;
  a.range_max = 20.0f;
  a.ranges = {1.0f, kNaN, kInf, 0.01f, 30.0f, 2.5f};
  a.intensities = {10, 20, 30, 40, 50, kNaN};
  bb.message(kScanConn, kT0 + 50 * kMs, b::laser_scan(a));
  bb.message(kPersonConn, kT0 + 60 * kMs, b::person(3, 1.5, -0.5));
  bb.message(kPersonConn, kT0 + 60 * kMs, b::person(4, 2.0, 0.25));
  bb.end_chunk();
  Built out;
  out.chunk2_at = bb.body_end();
  bb.begin_chunk(second);
  auto s2 = a;
  s2.seq = 8;
  s2.stamp_ns = kT0 + 100 * kMs;
  s2.ranges = {3.0f, -kInf, 0.02f, 20.0f, 4.0f, 5.0f};   // the limits themselves are echoes
  s2.intensities = {};
  bb.message(kScanConn, kT0 + 150 * kMs, b::laser_scan(s2));
  bb.message(kPersonConn, kT0 + 140 * kMs, b::person(3, 1.6, -0.4));
  // 90 deg: qz = sin 45, qw = cos 45.
  bb.message(kOdomConn, kT0 + 200 * kMs, b::odometry(kT0 + 200 * kMs, 1.0, 2.0, std::sqrt(0.5), std::sqrt(0.5)));
  bb.end_chunk();
  out.index_at = bb.body_end();
  out.bytes = bb.finish();
  return out;
}

struct Event {
  std::string channel;
  std::int64_t utime;
  std::vector<std::uint8_t> data;
};

std::vector<Event> read_log(const fs::path& p) {
  lcm::LogFile f(p.string(), "r");
  EXPECT_TRUE(f.good());
  std::vector<Event> out;
  while (const auto* e = f.readNextEvent()) {
    const auto* d = static_cast<const std::uint8_t*>(e->data);
    out.push_back({e->channel, e->timestamp, {d, d + e->datalen}});
  }
  return out;
}

template <class Msg>
Msg decode(const Event& e) {
  Msg m;
  EXPECT_EQ(m.decode(e.data.data(), 0, static_cast<int>(e.data.size())), static_cast<int>(e.data.size()));
  return m;
}

class ImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ssm_import_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_bag(const Bytes& b, const std::string& name = "in.bag") {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    return p;
  }
  ImportOptions options(const fs::path& bag) {
    ImportOptions o;
    o.bag = bag;
    o.out = dir_ / "out.lcm";
    return o;
  }
  // The refusal of `bag`: a BagError naming the file and `offset`; nothing but the bag in the directory.
  std::string expect_refused(const fs::path& bag, std::uint64_t offset) {
    std::string what;
    try {
      run_import(options(bag));
      ADD_FAILURE() << bag << " was imported";
    } catch (const BagError& e) {
      what = e.what();
      EXPECT_EQ(e.offset(), offset) << what;
      EXPECT_NE(what.find(bag.string() + ": byte " + std::to_string(offset) + ":"), std::string::npos) << what;
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 1) << "output left behind";
    return what;
  }
  fs::path dir_;
};

TEST_F(ImportTest, ScansAndPeopleFromAnUncompressedAndABz2ChunkMappedFieldByField) {
  const auto built = build();
  auto opt = options(write_bag(built.bytes));
  opt.poses_csv = dir_ / "poses.csv";
  const auto s = run_import(opt);

  const auto ev = read_log(opt.out);
  ASSERT_EQ(ev.size(), 4u);
  // Record order, chunk 2's messages by time: the person recorded at 100.140 s before the scan at 100.150 s.
  EXPECT_EQ(ev[0].channel, "SCAN_front_scan");
  EXPECT_EQ(ev[0].utime, 100'050'000);
  EXPECT_EQ(ev[1].channel, "GROUND_TRUTH");
  EXPECT_EQ(ev[1].utime, 100'060'000);
  EXPECT_EQ(ev[2].channel, "GROUND_TRUTH");
  EXPECT_EQ(ev[2].utime, 100'140'000);
  EXPECT_EQ(ev[3].channel, "SCAN_front_scan");
  EXPECT_EQ(ev[3].utime, 100'150'000);

  const auto a = decode<laser_scan_t>(ev[0]);
  EXPECT_EQ(a.utime, 100'000'000);        // the header stamp
  EXPECT_EQ(a.device_utime, 0);           // since the topic's first scan
  EXPECT_EQ(a.scanner_id, "front_scan");
  EXPECT_EQ(a.seq, 7);
  EXPECT_DOUBLE_EQ(a.angle_min_rad, -1.5);
  EXPECT_DOUBLE_EQ(a.angle_increment_rad, 0.5);
  EXPECT_FLOAT_EQ(static_cast<float>(a.range_min_m), 0.02f);
  EXPECT_FLOAT_EQ(static_cast<float>(a.range_max_m), 20.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(a.scan_time_s), 0.1f);
  EXPECT_EQ(a.ranges_m, (std::vector<float>{1.0f, 0, 0, 0, 0, 2.5f}));   // NaN, inf, below min, above max: no echo
  EXPECT_EQ(a.intensities, (std::vector<float>{10, 20, 30, 40, 50, 0}));
  EXPECT_EQ(a.sender, "scanner_front_scan");
  EXPECT_EQ(a.sender_seq, 1);
  EXPECT_EQ(a.sent_utime, 100'000'000);
  EXPECT_EQ(std::count(std::begin(a.auth_tag), std::end(a.auth_tag), 0), 32);   // unsigned

  const auto b = decode<laser_scan_t>(ev[3]);
  EXPECT_EQ(b.utime, 100'100'000);
  EXPECT_EQ(b.device_utime, 100'000);
  EXPECT_EQ(b.seq, 8);
  EXPECT_EQ(b.ranges_m, (std::vector<float>{3.0f, 0, 0.02f, 20.0f, 4.0f, 5.0f}));
  EXPECT_EQ(b.nintensities, 0);
  EXPECT_EQ(b.sender_seq, 2);

  const auto g1 = decode<ground_truth_t>(ev[1]);
  EXPECT_EQ(g1.utime, 100'060'000);   // a Person has no header: its record time
  ASSERT_EQ(g1.nhumans, 2);
  EXPECT_EQ(g1.humans[0].id, 3);
  EXPECT_DOUBLE_EQ(g1.humans[0].x_m, 1.5);
  EXPECT_DOUBLE_EQ(g1.humans[0].y_m, -0.5);
  EXPECT_EQ(g1.humans[1].id, 4);
  EXPECT_DOUBLE_EQ(g1.humans[1].x_m, 2.0);
  EXPECT_DOUBLE_EQ(g1.humans[1].y_m, 0.25);
  EXPECT_EQ(g1.contact_human_id, -1);
  EXPECT_DOUBLE_EQ(g1.min_distance_m, -1.0);
  const auto g2 = decode<ground_truth_t>(ev[2]);
  ASSERT_EQ(g2.nhumans, 1);
  EXPECT_EQ(g2.humans[0].id, 3);
  EXPECT_DOUBLE_EQ(g2.humans[0].x_m, 1.6);

  ASSERT_EQ(s.scanners.size(), 1u);
  EXPECT_EQ(s.scanners[0].scans, 2);
  EXPECT_EQ(s.scanners[0].zeroed_ranges, 5);
  EXPECT_EQ(s.scanners[0].beams_max, 6);
  EXPECT_DOUBLE_EQ(s.scanners[0].angle_max_rad, 1.0);
  EXPECT_DOUBLE_EQ(s.scanners[0].rate_hz(), 10.0);
  EXPECT_EQ(s.truth_messages, 2);
  EXPECT_EQ(s.truth_samples, 3);
  EXPECT_EQ(s.people, 2);
  EXPECT_EQ(s.bag.chunks, 2u);
  EXPECT_EQ(s.bag.compressions.at("bz2"), 1u);
  EXPECT_EQ(s.bag.chunk_infos, 2u);
  EXPECT_EQ(s.bag.index_records, 7u);
  // Odometry: (0,0,0) -> (1,2,90 deg); scan b (stamp 100.100 s) is halfway.
  EXPECT_EQ(s.odom_messages, 2);
  EXPECT_EQ(s.odom_frame, "odom");
  EXPECT_NEAR(s.odom_path_m, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(s.odom_heading_change_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(s.poses_written, 2);
  // The scanner ("laser") sits at (0.5, 0.1) on base_link (/tf): at 45 deg
  // its pose is the base's plus (0.5 cos 45 - 0.1 sin 45, 0.5 sin 45 + 0.1 cos 45).
  ASSERT_TRUE(s.scanners[0].mount.has_value());
  EXPECT_DOUBLE_EQ(s.scanners[0].mount->x, 0.5);
  EXPECT_DOUBLE_EQ(s.scanners[0].mount->y, 0.1);
  std::ifstream poses(opt.poses_csv);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(poses, line)) {
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream is(line);
    std::string id;
    double t = 0, v = 0;
    is >> t >> id;
    EXPECT_EQ(id, "front_scan");
    std::vector<double> row{t};
    while (is >> v) row.push_back(v);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2u);
  const double h = std::sqrt(0.5);
  const std::vector<std::vector<double>> expected{
      {100'000'000, 0, 0, 0, 0.5, 0.1, 0},
      {100'100'000, 0.5, 1.0, std::numbers::pi / 4, 0.5 + 0.5 * h - 0.1 * h, 1.0 + 0.5 * h + 0.1 * h, std::numbers::pi / 4}};
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(rows[r].size(), 7u);
    for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(rows[r][i], expected[r][i], 1e-12) << "row " << r << " column " << i;
  }
}

TEST_F(ImportTest, IdsRecordStampsAndATopicThatIsNotInTheBag) {
  auto opt = options(write_bag(build().bytes));
  opt.ids = {"front"};
  opt.record_stamps = true;
  run_import(opt);
  const auto ev = read_log(opt.out);
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_EQ(ev[0].channel, "SCAN_front");
  const auto a = decode<laser_scan_t>(ev[0]);
  EXPECT_EQ(a.scanner_id, "front");
  EXPECT_EQ(a.utime, 100'050'000);   // the record time

  auto bad = options(opt.bag);
  bad.out = dir_ / "other.lcm";
  bad.topics = {"/scan"};
  EXPECT_THROW(run_import(bad), std::runtime_error);
  EXPECT_FALSE(fs::exists(bad.out));
  EXPECT_THROW(run_import(opt), std::runtime_error);   // the output exists: never overwritten
}

TEST_F(ImportTest, SignedScansVerifyWithTheKeyAsTheDriversDo) {
  auto opt = options(write_bag(build().bytes));
  opt.key = test::test_key();
  run_import(opt);
  const auto ev = read_log(opt.out);
  const std::array<core::AuthKey, 1> keys{test::test_key()};
  ASSERT_EQ(ev[0].channel, "SCAN_front_scan");
  EXPECT_EQ(common::check_bytes(ev[0].data.data(), ev[0].data.size(), std::span<const core::AuthKey>(keys)),
            core::TagCheck::kValid);
  const auto a = decode<laser_scan_t>(ev[0]);
  EXPECT_EQ(a.sender, "scanner_front_scan");
  EXPECT_EQ(a.sender_seq, 1);
  EXPECT_EQ(a.ranges_m, (std::vector<float>{1.0f, 0, 0, 0, 0, 2.5f}));
}

TEST_F(ImportTest, TruthFromACsvInsteadOfTheBagsAnnotations) {
  const auto csv = dir_ / "truth.csv";
  std::ofstream(csv) << "t,id,x,y\n# two people at 100.08 s, one at 100.12 s\n100.12, 5, 1.0, 2.0\n"
                        "100.08,5,0.5,1.5\n100.08, 6, -1, -2\n";
  auto opt = options(write_bag(build().bytes));
  opt.truth_csv = csv;
  const auto s = run_import(opt);
  const auto ev = read_log(opt.out);
  ASSERT_EQ(ev.size(), 4u);   // 2 scans, 2 truth samples; the bag's Person messages ignored
  EXPECT_EQ(ev[1].channel, "GROUND_TRUTH");
  EXPECT_EQ(ev[1].utime, 100'080'000);
  const auto g = decode<ground_truth_t>(ev[1]);
  ASSERT_EQ(g.nhumans, 2);
  EXPECT_EQ(g.humans[0].id, 5);
  EXPECT_DOUBLE_EQ(g.humans[0].x_m, 0.5);
  EXPECT_EQ(g.humans[1].id, 6);
  EXPECT_DOUBLE_EQ(g.humans[1].y_m, -2.0);
  EXPECT_EQ(ev[2].utime, 100'120'000);
  EXPECT_EQ(s.people, 2);

  std::ofstream(dir_ / "bad.csv") << "100.0,1,2\n";
  EXPECT_THROW(load_truth_csv(dir_ / "bad.csv"), std::runtime_error);
}

TEST_F(ImportTest, PersonArraysAtTheirHeaderStampAndOdometryInAnotherFrameSkipped) {
  namespace b = test::bag;
  const Conn arrays{4, "/people", kPersonArrayType, "0", "std_msgs/Header header\nPerson[] people\n"};
  BagBuilder bb;
  bb.begin_chunk(BagBuilder::Compression::kBz2);
  b::Scan sc;
  sc.stamp_ns = kT0;
  sc.range_max = 10;
  sc.ranges = {1.0f};
  bb.message(kScanConn, kT0, b::laser_scan(sc));
  bb.message(kOdomConn, kT0, b::odometry(kT0, 0.0, 0.0, 0.0, 1.0));
  Bytes a;
  b::header(a, 1, kT0 + 30 * kMs, "laser");
  b::put32(a, 2);
  const auto p1 = b::person(8, -1.25, 3.5);
  const auto p2 = b::person(9, 0.75, 0.5);
  a.insert(a.end(), p1.begin(), p1.end());
  a.insert(a.end(), p2.begin(), p2.end());
  bb.message(arrays, kT0 + 70 * kMs, a);   // recorded 40 ms after its stamp
  bb.end_chunk();
  auto opt = options(write_bag(bb.finish()));
  opt.frame = "map";   // the odometry is in "odom": none used
  const auto s = run_import(opt);
  const auto ev = read_log(opt.out);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[1].channel, "GROUND_TRUTH");
  EXPECT_EQ(ev[1].utime, 100'070'000);
  const auto g = decode<ground_truth_t>(ev[1]);
  EXPECT_EQ(g.utime, 100'030'000);
  ASSERT_EQ(g.nhumans, 2);
  EXPECT_EQ(g.humans[0].id, 8);
  EXPECT_DOUBLE_EQ(g.humans[0].x_m, -1.25);
  EXPECT_DOUBLE_EQ(g.humans[0].y_m, 3.5);
  EXPECT_EQ(g.humans[1].id, 9);
  EXPECT_EQ(s.truth_source, "/people");
  EXPECT_EQ(s.odom_messages, 0);
  EXPECT_EQ(s.odom_skipped, 1);

  auto poses = options(opt.bag);
  poses.out = dir_ / "poses.lcm";
  poses.frame = "map";
  poses.poses_csv = dir_ / "poses.csv";
  EXPECT_THROW(run_import(poses), std::runtime_error);   // no odometry in that frame
  EXPECT_FALSE(fs::exists(poses.out));
  EXPECT_FALSE(fs::exists(poses.poses_csv));
}

TEST_F(ImportTest, AMessageThatDoesNotDecodeIsCountedAndSkipped) {
  namespace b = test::bag;
  BagBuilder bb;
  bb.begin_chunk(BagBuilder::Compression::kNone);
  b::Scan sc;
  sc.stamp_ns = kT0;
  sc.range_max = 10;
  sc.ranges = {1.0f, 2.0f};
  auto cut = b::laser_scan(sc);
  cut.resize(cut.size() - 3);   // the intensity count cut off
  bb.message(kScanConn, kT0, cut);
  sc.stamp_ns = kT0 + 100 * kMs;
  bb.message(kScanConn, kT0 + 100 * kMs, b::laser_scan(sc));
  auto long_person = b::person(1, 0, 0);
  long_person.push_back(0);   // a byte too many
  bb.message(kPersonConn, kT0 + 100 * kMs, long_person);
  bb.end_chunk();
  auto opt = options(write_bag(bb.finish()));
  const auto s = run_import(opt);
  EXPECT_EQ(s.decode_errors, 2);
  EXPECT_NE(s.first_decode_error.find("/robot/front_scan (chunk at byte 4109): message cut off in intensities"),
            std::string::npos) << s.first_decode_error;
  const auto ev = read_log(opt.out);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(decode<laser_scan_t>(ev[0]).utime, 100'100'000);
}

TEST_F(ImportTest, Bz2DataThatDoNotDecompressAreRefused) {
  auto bytes = build().bytes;
  const std::string sig = "BZh9";
  const auto at = std::search(bytes.begin(), bytes.end(), sig.begin(), sig.end());
  ASSERT_NE(at, bytes.end());
  at[20] ^= 0x55;   // inside the first compressed block
  const auto what = expect_refused(write_bag(bytes), build().chunk2_at);
  EXPECT_NE(what.find("bz2 data do not decompress"), std::string::npos) << what;
}

TEST_F(ImportTest, ABagCutAnywhereIsRefusedWithItsOffsetAndNoOutput) {
  const auto built = build();
  const auto& full = built.bytes;
  // (cut length, offset the error names): the magic, the bag header, record
  // boundaries (after the header, after chunk 1 and its index, before the
  // index section), inside chunk 1 and 2, inside the index section, the last byte.
  const std::uint64_t header_end = 4109;
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> cuts{
      {0, 0}, {5, 5}, {13, 13}, {100, 13}, {header_end - 1, 13},
      {header_end, header_end}, {header_end + 10, header_end}, {built.chunk2_at, built.chunk2_at},
      {built.chunk2_at + 40, built.chunk2_at}, {built.index_at, built.index_at},
      {built.index_at + 20, built.index_at}, {full.size() - 1, 0}};
  for (const auto& [len, offset] : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(len));
    const auto p = write_bag(Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(len)));
    if (len == full.size() - 1) {
      // The last chunk-info record is cut: its offset is the last record's start.
      try {
        run_import(options(p));
        ADD_FAILURE() << "imported";
      } catch (const BagError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
      }
      EXPECT_FALSE(fs::exists(dir_ / "out.lcm"));
      continue;
    }
    const auto what = expect_refused(p, offset);
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;
  }
}

TEST_F(ImportTest, CutsAllOverTheBagAreBagErrors) {
  const auto built = build();
  const auto& full = built.bytes;
  // Every 17th length (a file per cut costs ~3 ms) and every length near the record boundaries.
  std::set<std::size_t> lengths;
  for (std::size_t len = 0; len < full.size(); len += 17) lengths.insert(len);
  for (const std::size_t at : {std::size_t{13}, std::size_t{4109}, std::size_t(built.chunk2_at), std::size_t(built.index_at),
                               full.size()})
    for (std::size_t len = at - 3; len <= at + 3; ++len)
      if (len < full.size()) lengths.insert(len);
  for (const auto len : lengths) {
    const auto p = write_bag(Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(len)), "cut.bag");
    // The constructor checks the magic, read() the rest.
    EXPECT_THROW(BagReader(p).read({}), BagError) << "cut at " << len;
  }
}

TEST_F(ImportTest, WrongVersionLz4AndGarbageAreRefusedClearly) {
  auto v12 = build().bytes;
  const std::string old_magic = "#ROSBAG V1.2\n";   // as long as V2.0's
  std::copy(old_magic.begin(), old_magic.end(), v12.begin());
  EXPECT_NE(expect_refused(write_bag(v12, "v12.bag"), 0).find("'ROSBAG V1.2' is not supported"), std::string::npos);
  fs::remove(dir_ / "v12.bag");

  const auto lz4 = build(BagBuilder::Compression::kLz4);
  const auto what = expect_refused(write_bag(lz4.bytes, "lz4.bag"), lz4.chunk2_at);
  EXPECT_NE(what.find("chunk at byte " + std::to_string(lz4.chunk2_at) + ": lz4"), std::string::npos) << what;
  EXPECT_NE(what.find("rosbag decompress"), std::string::npos) << what;
  fs::remove(dir_ / "lz4.bag");

  Bytes junk(500);
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<std::uint8_t>(i * 37 + 11);
  EXPECT_NE(expect_refused(write_bag(junk, "junk.bag"), 0).find("not a ROS bag"), std::string::npos);
  fs::remove(dir_ / "junk.bag");

  Bytes after_magic = build().bytes;
  std::fill(after_magic.begin() + 13, after_magic.begin() + 17, 0xff);   // header length 4 GB
  EXPECT_NE(expect_refused(write_bag(after_magic, "garbage.bag"), 13).find("garbage"), std::string::npos);
  fs::remove(dir_ / "garbage.bag");
  fs::create_directories(dir_ / "dir.bag");
  EXPECT_NE(expect_refused(dir_ / "dir.bag", 0).find("not a regular file"), std::string::npos);
}

TEST_F(ImportTest, TheToolExitsTwoNamingTheFileAndLeavesNoOutput) {
  const auto full = build().bytes;
  const auto p = write_bag(Bytes(full.begin(), full.begin() + 4200));
  const auto out = dir_ / "out.lcm";
  const auto err = dir_ / "stderr.txt";
  const std::string cmd = std::string(SSM_IMPORT_BIN) + " rosbag " + p.string() + " -o " + out.string() + " 2>" + err.string();
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(fs::exists(out));
  std::stringstream text;
  text << std::ifstream(err).rdbuf();
  EXPECT_NE(text.str().find(p.string() + ": byte 4109: truncated"), std::string::npos) << text.str();

  const auto good = write_bag(full, "good.bag");
  const int ok = std::system((std::string(SSM_IMPORT_BIN) + " rosbag " + good.string() + " -o " + out.string() + " -q 2>" +
                              err.string()).c_str());
  EXPECT_EQ(WEXITSTATUS(ok), 0);
  EXPECT_EQ(read_log(out).size(), 4u);
}

}  // namespace
}  // namespace ssm::tools::rosbag
