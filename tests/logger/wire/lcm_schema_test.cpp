#include "ssm/logger/lcm_schema.hpp"

#include <gtest/gtest.h>

namespace ssm::logger::lcm_schema {
namespace {

// A type using every feature: constants, multi-name members, 2-D arrays with
// a variable and a fixed dimension, nested arrays, boolean, byte, float.
constexpr const char* kDemo = R"(package demo;
/* block
   comment */
struct inner_t { int16_t a; string s[2]; }
struct outer_t {
  const int32_t K = 3;
  int64_t utime;   // line comment
  int8_t n, m;
  double v[n][2];
  inner_t items[m];
  boolean flag;
  byte raw[4];
  float f;
}
)";

TEST(LcmSchema, ParsesMembersTypesAndDimensions) {
  const auto structs = parse(kDemo, "demo.lcm");
  ASSERT_EQ(structs.size(), 2u);
  const Struct& o = structs[1];
  EXPECT_EQ(o.full_name(), "demo.outer_t");
  ASSERT_EQ(o.members.size(), 8u);  // the constant is not a member
  EXPECT_EQ(o.members[1].name, "n");
  EXPECT_EQ(o.members[2].name, "m");
  const Member& v = o.members[3];
  EXPECT_EQ(v.type, "double");
  ASSERT_EQ(v.dims.size(), 2u);
  EXPECT_TRUE(v.dims[0].variable);
  EXPECT_EQ(v.dims[0].size, "n");
  EXPECT_FALSE(v.dims[1].variable);
  EXPECT_EQ(v.dims[1].fixed, 2);
  EXPECT_EQ(o.members[4].type, "demo.inner_t");  // qualified with the file's package
  EXPECT_FALSE(o.members[4].primitive.has_value());
  EXPECT_EQ(o.members[6].primitive, Primitive::kByte);
}

// Expected values: lcm-gen 1.3.1's generated C++ for exactly kDemo
// (outer_t::_computeHash base constant and getHash()).
TEST(LcmSchema, FingerprintsMatchLcmGen) {
  const auto structs = parse(kDemo, "demo.lcm");
  EXPECT_EQ(static_cast<uint64_t>(base_hash(structs[1])), 0xaee2c4fbdd9eb23eULL);
  Registry r;
  r.add_text(kDemo, "demo.lcm");
  r.finalize();
  EXPECT_EQ(r.fingerprint("demo.outer_t"), 0x391bb5b881a31684ULL);
  EXPECT_EQ(r.fingerprint("demo.inner_t"), 0x6dab15e06332d904ULL);
  EXPECT_EQ(r.find_by_fingerprint(0x391bb5b881a31684ULL)->name, "outer_t");
  EXPECT_EQ(r.find_by_fingerprint(0x1234), nullptr);
}

TEST(LcmSchema, StructurallyIdenticalTypesAreAmbiguousNotGuessed) {
  Registry r;
  r.add_text("package p; struct a_t { int32_t x; } struct b_t { int32_t x; }", "x.lcm");
  r.finalize();
  EXPECT_EQ(r.fingerprint("p.a_t"), r.fingerprint("p.b_t"));
  EXPECT_EQ(r.find_by_fingerprint(r.fingerprint("p.a_t")), nullptr);
}

TEST(LcmSchema, ErrorsNameTheSourceAndLine) {
  const auto message = [](const char* text) {
    try {
      parse(text, "bad.lcm");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("package p;\nstruct s {\n  double v[n];\n}"),
            "bad.lcm:3: array size 'n' is not an earlier scalar integer member of s");
  EXPECT_EQ(message("struct s { int32_t x }"), "bad.lcm:1: expected ';', got '}'");
  EXPECT_EQ(message("struct s { int32_t x; int8_t x; }"), "bad.lcm:1: duplicate member 'x'");
  EXPECT_EQ(message("enum e { A=1 }"), "bad.lcm:1: expected 'struct', got 'enum' (enums are not supported)");
  EXPECT_EQ(message("struct s { double v[0]; }"), "bad.lcm:1: array size must be positive, got 0");
  EXPECT_EQ(message("struct s {\n int32_t x;"), "bad.lcm:2: unexpected end of file");
  EXPECT_EQ(message("/* open"), "bad.lcm:1: unterminated /* comment");
  EXPECT_EQ(message(""), "bad.lcm:1: no struct defined");
}

TEST(LcmSchema, UnknownNestedTypeIsReportedAtFinalize) {
  Registry r;
  r.add_text("package p; struct s { q.other_t o; }", "s.lcm");
  try {
    r.finalize();
    FAIL() << "finalize accepted an unknown type";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "struct p.s: member 'o' has unknown type q.other_t");
  }
}

TEST(LcmSchema, DuplicateStructIsRejected) {
  Registry r;
  r.add_text("package p; struct s { int8_t a; }", "a.lcm");
  EXPECT_THROW(r.add_text("package p; struct s { int8_t b; }", "b.lcm"), ParseError);
}

}  // namespace
}  // namespace ssm::logger::lcm_schema
