#include "ssm/logger/lcm_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(LcmJson, DecodesEveryKindOfMember) {
  const auto r = demo_registry();
  const Decoded d = decode(r, *r.find("demo.outer_t"), kEncoded.data(), kEncoded.size());
  EXPECT_EQ(d.json,
            R"({"utime":-5,"n":1,"m":1,"v":[[1.5,-0]],"items":[{"a":-2,"s":["x","\u00ff"]}],)"
            R"("flag":true,"raw":[0,255,7,128],"f":0.1})");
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

TEST(LcmJson, NonFiniteNumbersStayValidJson) {
  std::string s;
  append_double(s, NAN);
  s += ',';
  append_double(s, INFINITY);
  s += ',';
  append_float(s, -INFINITY);
  s += ',';
  append_double(s, 0.1);
  s += ',';
  append_double(s, 1e300);
  EXPECT_EQ(s, R"("nan","inf","-inf",0.1,1e+300)");
}

TEST(LcmJson, StringsAreEscapedAndAlwaysValidUtf8) {
  std::string s;
  append_string(s, std::string("a\"b\\c\n\t\x01\x7f") + "\xc3\xa9" + "\xe2\x82\xac" + "\xc3" + "\xed\xa0\x80");
  EXPECT_EQ(s, "\"a\\\"b\\\\c\\n\\t\\u0001\\u007f\xc3\xa9\xe2\x82\xac\\u00c3\\u00ed\\u00a0\\u0080\"");
}

TEST(LcmJson, FingerprintHelpers) {
  EXPECT_EQ(fingerprint_hex(0x391bb5b881a31684ULL), "0x391bb5b881a31684");
  EXPECT_EQ(read_fingerprint(kEncoded.data(), kEncoded.size()), 0x391bb5b881a31684ULL);
  EXPECT_FALSE(read_fingerprint(kEncoded.data(), 7).has_value());
}

}  // namespace
}  // namespace ssm::logger::lcm_json
