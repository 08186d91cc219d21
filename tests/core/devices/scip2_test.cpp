#include "ssm/core/devices/scip2.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ssm::core::scip2 {
namespace {

// A UTM-30LX-EW's PP answer. Checksums hand-computed over "KEY:VALUE", the ';'
// excluded: MODL:UTM-30LX-EW 1113 & 63 = 25 -> 'I'; DMIN:23 455 -> 7 -> '7';
// DMAX:60000 602 -> 26 -> 'J'; ARES:1440 558 -> 46 -> '^'; AMIN:0 399 -> 15 -> '?';
// AMAX:1080 554 -> 42 -> 'Z'; AFRT:540 512 -> 0 -> '0'; SCAN:2400 549 -> 37 -> 'U'.
constexpr const char* kUtm30lxPp =
    "PP\n00P\nMODL:UTM-30LX-EW;I\nDMIN:23;7\nDMAX:60000;J\nARES:1440;^\nAMIN:0;?\nAMAX:1080;Z\nAFRT:540;0\n"
    "SCAN:2400;U\n\n";

// A block's text is a view valid until the next call: kept as copies.
struct OwnedBlock {
  std::string text, error;
};
std::vector<OwnedBlock> all_blocks(Framer& f) {
  std::vector<OwnedBlock> out;
  while (auto b = f.next()) out.push_back({std::string(b->text), b->error});
  return out;
}

TEST(Scip2Encoding, HandComputedValues) {
  // "1Dh": '1'-0x30 = 1, 'D'-0x30 = 20, 'h'-0x30 = 56 -> (1 << 12) | (20 << 6) | 56 = 4096 + 1280 + 56 = 5432.
  EXPECT_EQ(decode_chars("1Dh"), 5432u);
  // "CB": 19 * 64 + 18 = 1234.
  EXPECT_EQ(decode_chars("CB"), 1234u);
  // "m2@0": 61 << 18 | 2 << 12 | 16 << 6 | 0 = 15990784 + 8192 + 1024 = 16000000.
  EXPECT_EQ(decode_chars("m2@0"), 16000000u);
  EXPECT_EQ(decode_chars("0"), 0u);
  EXPECT_EQ(decode_chars("o"), 63u);
  EXPECT_FALSE(decode_chars("p"));      // 0x70: beyond 0x30 + 63
  EXPECT_FALSE(decode_chars("1/"));     // 0x2F: below 0x30
  EXPECT_FALSE(decode_chars(""));
  EXPECT_FALSE(decode_chars("00000"));  // 30 bits: no SCIP field is that wide
  std::string s;
  encode_chars(5432, 3, s);
  encode_chars(1234, 2, s);
  encode_chars(16000000, 4, s);
  EXPECT_EQ(s, "1DhCBm2@0");
}

TEST(Scip2Checksum, HandComputedValues) {
  // "Hokuyo": 72 + 111 + 107 + 117 + 121 + 111 = 639; 639 & 63 = 63; + 0x30 = 'o'.
  EXPECT_EQ(checksum("Hokuyo"), 'o');
  // "00": 0x30 + 0x30 = 96; 96 & 63 = 32; + 48 = 80 = 'P'.
  EXPECT_EQ(checksum("00"), 'P');
  // "99": 57 + 57 = 114; 114 & 63 = 50; + 48 = 98 = 'b'.
  EXPECT_EQ(checksum("99"), 'b');
  // "AMIN:0": 65 + 77 + 73 + 78 + 58 + 48 = 399; & 63 = 15; + 48 = '?' (with the ';' it would be ':').
  EXPECT_EQ(parameter_line("AMIN", "0"), "AMIN:0;?");
  // The specification's parameter-line example: "PROT:SCIP 2.0" = 862; & 63 = 30; + 48 = 'N'.
  EXPECT_EQ(parameter_line("PROT", "SCIP 2.0"), "PROT:SCIP 2.0;N");
}

TEST(Scip2Command, FormatsAndParsesMdMe) {
  EXPECT_EQ(format_scan_command({false, 0, 1080, 1, 0, 0}), "MD0000108001000\n");
  EXPECT_EQ(format_scan_command({true, 44, 725, 2, 1, 99}), "ME0044072502199\n");
  const auto c = parse_scan_command("ME0044072502199;tag");
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->intensities);
  EXPECT_EQ(c->start_step, 44);
  EXPECT_EQ(c->end_step, 725);
  EXPECT_EQ(c->cluster, 2);
  EXPECT_EQ(c->interval, 1);
  EXPECT_EQ(c->scans, 99);
  EXPECT_EQ(scan_values(*c), 341);  // (725 - 44 + 1) / 2
  EXPECT_EQ(parse_scan_command("MD0000108000000")->cluster, 1);  // 00 as 01
  EXPECT_EQ(scan_values({false, 0, 1080, 1, 0, 0}), 1081);
  EXPECT_EQ(scan_values({false, 0, 1080, 3, 0, 0}), 361);  // ceil(1081 / 3)
  EXPECT_FALSE(parse_scan_command("MS0000108001000"));
  EXPECT_FALSE(parse_scan_command("MD00001080010"));
  EXPECT_FALSE(parse_scan_command("MD000010800100x"));
  EXPECT_FALSE(parse_scan_command("MD0000108001000x"));
}

TEST(Scip2Framer, UtmParametersSplitByteByByte) {
  Framer f;
  std::vector<std::string> texts;
  const std::string pp = kUtm30lxPp;
  for (std::size_t i = 0; i < pp.size(); ++i) {
    f.feed(pp.substr(i, 1));
    while (auto b = f.next()) {
      EXPECT_EQ(i, pp.size() - 1) << "a block before its empty line";
      EXPECT_TRUE(b->error.empty());
      texts.emplace_back(b->text);
    }
  }
  ASSERT_EQ(texts.size(), 1u);
  std::string why;
  const auto r = split_reply(texts[0], true, why);
  ASSERT_TRUE(r) << why;
  EXPECT_EQ(r->echo, "PP");
  EXPECT_EQ(r->status, "00");
  const auto p = parse_parameters(r->lines, why);
  ASSERT_TRUE(p) << why;
  EXPECT_EQ(p->model, "UTM-30LX-EW");
  EXPECT_EQ(p->dmin_mm, 23);
  EXPECT_EQ(p->dmax_mm, 60000);
  EXPECT_EQ(p->ares, 1440);
  EXPECT_EQ(p->amin, 0);
  EXPECT_EQ(p->amax, 1080);
  EXPECT_EQ(p->afrt, 540);
  EXPECT_EQ(p->scan_rpm, 2400);
  EXPECT_EQ(f.counters().garbage_bytes, 0u);
}

TEST(Scip2Framer, GarbageBetweenBlocksIsSkippedAndCounted) {
  Framer f;
  // 5 bytes of binary junk glued to the echo, a junk line of 4 + LF, a stray LF.
  f.feed(std::string("\x01\x02zz\xff") + "QT\n00P\n\n" + "junk\n" + "\n" + "BM\n00P\n\n");
  const auto blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].text, "QT\n00P");
  EXPECT_EQ(blocks[1].text, "BM\n00P");
  EXPECT_EQ(f.counters().garbage_bytes, 5u + 5u + 1u);
}

TEST(Scip2Framer, AnEchoWithoutStatusLineWasGarbage) {
  // "QT" then a line that is no status: the QT was junk, the next line starts a block.
  Framer f;
  f.feed("QTfoo\nVV\n00P\n\n");
  auto blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].text, "VV\n00P");
  EXPECT_EQ(f.counters().garbage_bytes, 6u);
  // An "echo" and at once the empty line: junk too (all 8 bytes), not a malformed block.
  f.feed("xxPPxx\n\nQT\n00P\n\n");
  blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].text, "QT\n00P");
  EXPECT_EQ(f.counters().garbage_bytes, 6u + 8u);
}

TEST(Scip2Framer, OverlongLinesAndEndlessBlocksAreBoundedAndDropped) {
  Framer f;
  // In a block: a 200-byte line -> one error, then skipped up to the empty line.
  f.feed("MD0000108001000\n99b\n" + std::string(200, '0'));
  auto blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_NE(blocks[0].error.find("longer than"), std::string::npos);
  f.feed(std::string(10000, '0') + "\n" + "more\n\nQT\n00P\n\n");
  blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].text, "QT\n00P");
  // Outside a block: endless junk without LF is counted and not kept.
  f.feed(std::string(100000, 'x'));
  EXPECT_FALSE(f.next());
  EXPECT_EQ(f.counters().garbage_bytes, 100000u - kMaxEchoBytes);
  // Too many lines.
  f.reset();
  std::string many = "MD0000108001000\n99b\n";
  for (std::size_t i = 0; i < kMaxBlockLines + 5; ++i) many += "01\n";
  f.feed(many + "\n");
  blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_NE(blocks[0].error.find("more than"), std::string::npos);
}

TEST(Scip2Framer, ResetForgetsAPartialBlock) {
  Framer f;
  f.feed("MD0000108001000\n99b\n0");
  EXPECT_FALSE(f.next());
  f.reset();
  f.feed("00\n\nQT\n00P\n\n");  // the tail of the cut block is an empty line: nothing; then QT
  const auto blocks = all_blocks(f);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].text, "QT\n00P");
}

// A scan block for 30 values 1000 + i over steps 0..29: 90 characters, 64 + 26.
std::string scan_block(bool intensities = false) {
  std::vector<std::uint32_t> r, in;
  for (std::uint32_t i = 0; i < 30; ++i) {
    r.push_back(1000 + i);
    in.push_back(500 + i);
  }
  return format_scan({intensities, 0, 29, 1, 0, 0}, 0x123456, r, in);
}

TEST(Scip2Scan, AValueSpansTwoLines) {
  const std::string b = scan_block();
  // Echo, "99b", the timestamp line, 64 + sum, 26 + sum, empty line.
  EXPECT_EQ(b.substr(0, 20), "MD0000002901000\n99b\n");
  Framer f;
  f.feed(b);
  const auto blk = f.next();
  ASSERT_TRUE(blk);
  std::string why;
  const auto r = split_reply(blk->text, false, why);
  ASSERT_TRUE(r) << why;
  ASSERT_EQ(r->lines.size(), 3u);
  EXPECT_EQ(r->lines[1].size(), 64u);
  EXPECT_EQ(r->lines[2].size(), 26u);
  ScanData d;
  ASSERT_TRUE(decode_scan(*r, d, why)) << why;
  EXPECT_EQ(d.timestamp_ms, 0x123456u);
  ASSERT_EQ(d.ranges_mm.size(), 30u);
  EXPECT_EQ(d.ranges_mm[21], 1021u);  // characters 63..65: across the line break
  EXPECT_EQ(d.ranges_mm[29], 1029u);
  EXPECT_TRUE(d.intensities.empty());
}

TEST(Scip2Scan, MeInterleavesDistanceAndIntensity) {
  Framer f;
  f.feed(scan_block(true));
  const auto blk = f.next();
  ASSERT_TRUE(blk);
  std::string why;
  const auto r = split_reply(blk->text, false, why);
  ASSERT_TRUE(r) << why;
  ScanData d;
  ASSERT_TRUE(decode_scan(*r, d, why)) << why;
  ASSERT_EQ(d.ranges_mm.size(), 30u);
  ASSERT_EQ(d.intensities.size(), 30u);
  EXPECT_EQ(d.ranges_mm[10], 1010u);
  EXPECT_EQ(d.intensities[10], 510u);
}

std::string decode_error(const std::string& block) {
  Framer f;
  f.feed(block);
  const auto blk = f.next();
  if (!blk) return "no block";
  if (!blk->error.empty()) return blk->error;
  std::string why;
  const auto r = split_reply(blk->text, false, why);
  if (!r) return why;
  ScanData d;
  return decode_scan(*r, d, why) ? "" : why;
}

TEST(Scip2Scan, EveryMalformedKindIsRejected) {
  const std::string good = scan_block();
  ASSERT_EQ(decode_error(good), "");
  // A wrong checksum in a data line (the first data line starts at 16 + 4 + 6 = 26, its sum 64 later).
  std::string bad_sum = good;
  bad_sum[26 + 64] = bad_sum[26 + 64] == '0' ? '1' : '0';
  EXPECT_NE(decode_error(bad_sum).find("bad checksum in line 4"), std::string::npos) << decode_error(bad_sum);
  // A wrong status checksum.
  std::string bad_status = good;
  bad_status[18] = 'c';
  EXPECT_NE(decode_error(bad_status).find("bad status line"), std::string::npos);
  // A line of the wrong length: the first data line 63 characters (its sum fixed), the second 27.
  std::vector<std::string> lines = {"MD0000002901000", "99b", with_checksum("1234")};
  std::string data;
  for (std::uint32_t i = 0; i < 30; ++i) encode_chars(1000 + i, 3, data);
  lines.push_back(with_checksum(data.substr(0, 63)));
  lines.push_back(with_checksum(data.substr(63)));
  std::string wrong_len;
  for (const auto& l : lines) wrong_len += l + "\n";
  EXPECT_NE(decode_error(wrong_len + "\n").find("data line 1 has 63 characters"), std::string::npos);
  // A lying count: the echo asks for steps 0..30 (31 values), the data holds 30.
  lines = {"MD0000003001000", "99b", with_checksum("1234"), with_checksum(data.substr(0, 64)),
           with_checksum(data.substr(64))};
  std::string lying;
  for (const auto& l : lines) lying += l + "\n";
  EXPECT_NE(decode_error(lying + "\n").find("90 data characters, the echo asks for 31 values"), std::string::npos)
      << decode_error(lying + "\n");
  // No timestamp.
  EXPECT_EQ(decode_error("MD0000002901000\n99b\n\n"), "no timestamp line");
}

TEST(Scip2Parameters, MissingOrInconsistentValuesAreRefused) {
  std::string why;
  std::vector<std::string_view> lines{"DMIN:20", "DMAX:30000", "ARES:1440", "AMIN:0", "AMAX:1080", "AFRT:540"};
  EXPECT_TRUE(parse_parameters(lines, why)) << why;  // SCAN is optional
  lines[2] = "ARES:0";
  EXPECT_FALSE(parse_parameters(lines, why));
  lines[2] = "ARES:x";
  EXPECT_FALSE(parse_parameters(lines, why));
  EXPECT_EQ(why, "PP ARES not a number: 'x'");
  lines.erase(lines.begin() + 2);
  EXPECT_FALSE(parse_parameters(lines, why));
  EXPECT_EQ(why, "PP without ARES");
}

}  // namespace
}  // namespace ssm::core::scip2
