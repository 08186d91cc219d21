#include "ssm/logger/lcm_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace ssm::logger::lcm_json {
namespace {

constexpr const char* kDemo = R"(package demo;
struct inner_t { int16_t a; string s[2]; }
struct outer_t {
  const int32_t K = 3;
  int64_t utime;
  int8_t n, m;
  double v[n][2];
  inner_t items[m];
  boolean flag;
  byte raw[4];
  float f;
})";

std::vector<uint8_t> from_hex(const std::string& hex) {
  std::vector<uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out.push_back(static_cast<uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return out;
}

// Bytes encoded by lcm-gen 1.3.1's C++ for outer_t{utime=-5, n=1, m=1,
// v={{1.5,-0.0}}, items={{a=-2, s={"x","\xff"}}}, flag=1, raw={0,255,7,128}, f=0.1f}.
const std::vector<uint8_t> kEncoded = from_hex(
    "391bb5b881a31684fffffffffffffffb01013ff80000000000008000000000000000fffe00000002780000000002ff000100ff07803dcccccd");

lcm_schema::Registry demo_registry() {
  lcm_schema::Registry r;
  r.add_text(kDemo, "demo.lcm");
  r.finalize();
  return r;
}

// How the project writes it (common::json_text, which this pure library cannot link).
std::string text(const nlohmann::ordered_json& j) {
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

TEST(LcmJson, DecodesEveryKindOfMember) {
  const auto r = demo_registry();
  const Decoded d = decode(r, *r.find("demo.outer_t"), kEncoded.data(), kEncoded.size());
  // Members in .lcm order; the float 0.1f as 0.1 (its shortest form), not
  // 0.10000000149011612; the stray byte 0xff as U+FFFD.
  EXPECT_EQ(text(d.msg),
            R"({"utime":-5,"n":1,"m":1,"v":[[1.5,-0.0]],"items":[{"a":-2,"s":["x",")" "\xef\xbf\xbd" R"("]}],)"
            R"("flag":true,"raw":[0,255,7,128],"f":0.1})");
  EXPECT_TRUE(d.msg["utime"].is_number_integer());
  EXPECT_EQ(static_cast<float>(d.msg["f"].get<double>()), 0.1f);
  EXPECT_EQ(d.consumed, kEncoded.size());
}

TEST(LcmJson, EveryTruncationIsADecodeErrorNeverACrash) {
  const auto r = demo_registry();
  for (std::size_t n = 0; n < kEncoded.size(); ++n)
    EXPECT_THROW(decode(r, *r.find("demo.outer_t"), kEncoded.data(), n), DecodeError) << n;
}

TEST(LcmJson, WrongFingerprintAndBadLengthsAreErrors) {
  const auto r = demo_registry();
  auto bad = kEncoded;
  bad[0] ^= 1;
  EXPECT_THROW(decode(r, *r.find("demo.outer_t"), bad.data(), bad.size()), DecodeError);
  bad = kEncoded;
  bad[16] = 0x80;  // n = -128
  try {
    decode(r, *r.find("demo.outer_t"), bad.data(), bad.size());
    FAIL();
  } catch (const DecodeError& e) {
    EXPECT_EQ(std::string(e.what()), "demo.outer_t.v: negative size n=-128 at payload offset 18");
    EXPECT_EQ(e.offset(), 18u);
  }
  bad = kEncoded;
  bad[16] = 0x7f;  // n = 127 rows of 16 bytes: more than the payload holds
  EXPECT_THROW(decode(r, *r.find("demo.outer_t"), bad.data(), bad.size()), DecodeError);
}

TEST(LcmJson, NonFiniteNumbersAreNullAndFloatsReadBackExactly) {
  lcm_schema::Registry r;
  r.add_text("package demo; struct f_t { float a[5]; double b[3]; }", "f.lcm");
  r.finalize();
  const float fs[5] = {NAN, INFINITY, -INFINITY, 3.4028235e38f, 1.17549435e-38f};
  const double ds[3] = {NAN, 1e300, 0.1};
  std::vector<uint8_t> bytes(8);
  const uint64_t fp = r.fingerprint("demo.f_t");
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<uint8_t>(fp >> (56 - 8 * i));
  for (const float f : fs) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int i = 3; i >= 0; --i) bytes.push_back(static_cast<uint8_t>(u >> (8 * i)));
  }
  for (const double x : ds) {
    uint64_t u;
    std::memcpy(&u, &x, 8);
    for (int i = 7; i >= 0; --i) bytes.push_back(static_cast<uint8_t>(u >> (8 * i)));
  }
  const Decoded d = decode(r, *r.find("demo.f_t"), bytes.data(), bytes.size());
  EXPECT_EQ(text(d.msg), R"({"a":[null,null,null,3.4028235e+38,1.1754944e-38],"b":[null,1e+300,0.1]})");
  const auto back = nlohmann::ordered_json::parse(text(d.msg));
  EXPECT_EQ(static_cast<float>(back["a"][3].get<double>()), fs[3]);
  EXPECT_EQ(static_cast<float>(back["a"][4].get<double>()), fs[4]);
}

TEST(LcmJson, FingerprintHelpers) {
  EXPECT_EQ(fingerprint_hex(0x391bb5b881a31684ULL), "0x391bb5b881a31684");
  EXPECT_EQ(read_fingerprint(kEncoded.data(), kEncoded.size()), 0x391bb5b881a31684ULL);
  EXPECT_FALSE(read_fingerprint(kEncoded.data(), 7).has_value());
}

}  // namespace
}  // namespace ssm::logger::lcm_json
