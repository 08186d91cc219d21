#include "ssm/common/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace ssm::common {
namespace {

TEST(JsonText, IndentedLayoutOneMemberPerLineInInsertionOrder) {
  Json j;
  j["b"] = 1;  // not sorted: members keep the order they were added in
  j["a"] = {1.5, "x"};
  j["c"] = Json::object();
  j["d"] = true;
  EXPECT_EQ(json_text(j, JsonLayout::kIndented),
            "{\n"
            "  \"b\": 1,\n"
            "  \"a\": [\n"
            "    1.5,\n"
            "    \"x\"\n"
            "  ],\n"
            "  \"c\": {},\n"
            "  \"d\": true\n"
            "}");
  EXPECT_EQ(json_text(j, JsonLayout::kCompact), R"({"b":1,"a":[1.5,"x"],"c":{},"d":true})");
}

TEST(JsonText, NotANumberIsNullAndEmptyOptionalIsNull) {
  const Json j = {std::nan(""),
                  std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  std::optional<double>(),
                  std::optional<double>(2.5),
                  std::optional<int>(3)};
  EXPECT_EQ(json_text(j, JsonLayout::kCompact), "[null,null,null,null,2.5,3]");
}

TEST(JsonText, DoublesRoundTripAndInt64StampsAreExactIntegers) {
  const double third = 1.0 / 3.0, sum = 0.1 + 0.2, tiny = 5e-324, big = 1.7976931348623157e308;
  const std::int64_t stamp_us = 1'700'000'000'123'457;  // more digits than a double holds exactly (2^53 ~ 9e15)
  const std::int64_t huge = std::numeric_limits<std::int64_t>::max();
  const std::uint64_t seq = std::numeric_limits<std::uint64_t>::max();
  const Json j = {third, sum, tiny, big, stamp_us, huge, seq, -9'000'000'000};
  const std::string text = json_text(j, JsonLayout::kCompact);
  EXPECT_EQ(text,
            "[0.3333333333333333,0.30000000000000004,5e-324,1.7976931348623157e+308,1700000000123457,"
            "9223372036854775807,18446744073709551615,-9000000000]");
  const Json back = Json::parse(text);
  EXPECT_EQ(back[0].get<double>(), third);
  EXPECT_EQ(back[1].get<double>(), sum);
  EXPECT_EQ(back[2].get<double>(), tiny);
  EXPECT_EQ(back[3].get<double>(), big);
  EXPECT_EQ(back[4].get<std::int64_t>(), stamp_us);
  EXPECT_EQ(back[5].get<std::int64_t>(), huge);
  EXPECT_EQ(back[6].get<std::uint64_t>(), seq);
}

TEST(JsonText, EscapesAndReplacesBytesThatAreNotUtf8) {
  Json j;
  j["k\""] = "a\"b\\c\nd\te\r\x01\x1f";
  j["utf8"] = "\xc3\xa9\xe2\x82\xac";      // kept as UTF-8, not \u-escaped
  j["bad"] = std::string("x\xff" "y");     // a stray byte: U+FFFD, never an exception
  EXPECT_EQ(json_text(j, JsonLayout::kCompact),
            "{\"k\\\"\":\"a\\\"b\\\\c\\nd\\te\\r\\u0001\\u001f\",\"utf8\":\"\xc3\xa9\xe2\x82\xac\","
            "\"bad\":\"x\xef\xbf\xbdy\"}");
}

}  // namespace
}  // namespace ssm::common
