#include "ssm/common/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ssm::common {
namespace {

TEST(JsonWriter, IndentedLayoutOneMemberPerLine) {
  JsonWriter j;
  j.begin_object().key("a").value(1).key("b").begin_array().value(1.5).value("x").end_array();
  j.key("c").begin_object().end_object().key("d").value(true).end_object();
  EXPECT_EQ(j.str(),
            "{\n"
            "  \"a\": 1,\n"
            "  \"b\": [\n"
            "    1.5,\n"
            "    \"x\"\n"
            "  ],\n"
            "  \"c\": {},\n"
            "  \"d\": true\n"
            "}");
  // line_break() only matters inline.
  JsonWriter k;
  k.begin_object().key("a").value(1).line_break().key("b").value(2).end_object();
  EXPECT_EQ(k.str(), "{\n  \"a\": 1,\n  \"b\": 2\n}");
}

TEST(JsonWriter, NumbersNonFiniteAsNullAndFixedDecimals) {
  JsonWriter j(JsonWriter::Layout::kInline);
  j.begin_array()
      .value(0.1 + 0.2)                                      // %.6g
      .value(std::nan(""))
      .value(std::numeric_limits<double>::infinity())
      .value(std::optional<double>())
      .value(std::optional<double>(2.0))
      .value(std::int64_t{-9'000'000'000})
      .value(std::uint64_t{18'000'000'000})
      .fixed(1.23456, 3)
      .fixed(2.0, 1)
      .fixed(std::nan(""), 2)
      .null()
      .end_array();
  EXPECT_EQ(j.str(), "[0.3, null, null, null, 2, -9000000000, 18000000000, 1.235, 2.0, null, null]");
}

TEST(JsonWriter, InlineLayoutWithLineBreaks) {
  JsonWriter j(JsonWriter::Layout::kInline);
  j.begin_object().key("a").value(1).key("e").begin_array().end_array();
  j.line_break().key("b").begin_object().key("c").fixed(2.5, 2).key("d").null().end_object();
  j.line_break().key("f").value(false).end_object();
  EXPECT_EQ(j.str(), "{\"a\": 1, \"e\": [],\n \"b\": {\"c\": 2.50, \"d\": null},\n \"f\": false}");
}

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(json_escape("plain"), "\"plain\"");
  EXPECT_EQ(json_escape("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_escape("l1\nl2\tx\r"), "\"l1\\nl2\\tx\\r\"");
  EXPECT_EQ(json_escape(std::string_view("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  JsonWriter j(JsonWriter::Layout::kInline);
  j.begin_object().key("k\"").value("v\\").end_object();
  EXPECT_EQ(j.str(), "{\"k\\\"\": \"v\\\\\"}");
}

}  // namespace
}  // namespace ssm::common
