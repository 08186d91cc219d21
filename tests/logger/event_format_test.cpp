#include "ssm/logger/event_format.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ssm::logger {
namespace {

void put_be(std::vector<uint8_t>& b, uint64_t v, int n) {
  for (int i = n - 1; i >= 0; --i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// One event, built by hand from the format: magic, eventnum, utime, lengths, channel, payload.
std::vector<uint8_t> event_bytes(const std::string& channel, const std::vector<uint8_t>& payload,
                                 int64_t eventnum = 7, int64_t utime = 1'000'123,
                                 uint32_t magic = kEventMagic) {
  std::vector<uint8_t> b;
  put_be(b, magic, 4);
  put_be(b, static_cast<uint64_t>(eventnum), 8);
  put_be(b, static_cast<uint64_t>(utime), 8);
  put_be(b, channel.size(), 4);
  put_be(b, payload.size(), 4);
  b.insert(b.end(), channel.begin(), channel.end());
  b.insert(b.end(), payload.begin(), payload.end());
  return b;
}

TEST(EventFormat, ParsesAGoodEventInPlace) {
  auto b = event_bytes("TRACKS", {1, 2, 3});
  b.push_back(0xED);  // the next event's first byte: not part of this one
  const ParsedEvent e = parse_event(b.data(), b.size());
  ASSERT_TRUE(e.ok()) << event_error_text(e);
  EXPECT_FALSE(e.error());
  EXPECT_EQ(e.bytes, 28u + 6u + 3u);
  EXPECT_EQ(e.eventnum, 7);
  EXPECT_EQ(e.utime, 1'000'123);
  EXPECT_EQ(e.channel, "TRACKS");
  EXPECT_EQ(reinterpret_cast<const uint8_t*>(e.channel.data()), b.data() + 28);  // no copy
  EXPECT_EQ(e.data, b.data() + 34);
  EXPECT_EQ(e.size, 3u);
  // An empty payload is a valid event.
  const auto empty = event_bytes("A", {});
  EXPECT_TRUE(parse_event(empty.data(), empty.size()).ok());
  EXPECT_EQ(parse_event(empty.data(), empty.size()).bytes, 29u);
}

TEST(EventFormat, RejectsABadMagicEvenWhenOnlyPartlyPresent) {
  const auto b = event_bytes("A", {1}, 0, 0, 0x00A1DA01);
  ParsedEvent e = parse_event(b.data(), b.size());
  EXPECT_EQ(e.status, EventStatus::kBadMagic);
  EXPECT_TRUE(e.error());
  EXPECT_EQ(event_error_text(e), "bad event magic 0x00a1da01");
  // Two bytes of garbage at a file's end are an error, not a cut-off event.
  const uint8_t junk[] = {'x', 'y'};
  e = parse_event(junk, 2);
  EXPECT_EQ(e.status, EventStatus::kBadMagic);
  EXPECT_EQ(event_error_text(e), "bad event magic 0x00007879");
}

TEST(EventFormat, ATruncatedHeaderNeedsTheWholeHeader) {
  const auto b = event_bytes("TRACKS", {1, 2, 3});
  for (std::size_t have : {0, 2, 4, 27}) {
    const ParsedEvent e = parse_event(b.data(), have);
    EXPECT_EQ(e.status, EventStatus::kIncomplete) << have;
    EXPECT_FALSE(e.error());
    EXPECT_EQ(e.bytes, kEventHeaderBytes) << have;
  }
}

TEST(EventFormat, AnEventPastTheEndOfTheBufferIsIncompleteWithItsSize) {
  const auto b = event_bytes("TRACKS", std::vector<uint8_t>(100, 9));
  for (std::size_t have : {std::size_t{28}, std::size_t{33}, std::size_t{34}, b.size() - 1}) {
    const ParsedEvent e = parse_event(b.data(), have);
    EXPECT_EQ(e.status, EventStatus::kIncomplete) << have;
    EXPECT_EQ(e.bytes, b.size()) << have;
  }
  EXPECT_TRUE(parse_event(b.data(), b.size()).ok());
}

TEST(EventFormat, RejectsImpossibleLengthsAndANulInTheChannel) {
  auto b = event_bytes("TRACKS", {1});
  b[20] = b[21] = b[22] = b[23] = 0;  // channel length 0
  ParsedEvent e = parse_event(b.data(), b.size());
  EXPECT_EQ(e.status, EventStatus::kBadChannelLength);
  EXPECT_EQ(event_error_text(e), "impossible channel length 0");
  b = event_bytes("TRACKS", {1});
  b[23] = 0x04;  b[22] = 0x04;  // 1028 > kMaxChannelBytes
  EXPECT_EQ(event_error_text(parse_event(b.data(), b.size())), "impossible channel length 1028");
  b = event_bytes("TRACKS", {1});
  b[24] = 0xFF;  // negative payload length, checked before the event is whole
  e = parse_event(b.data(), kEventHeaderBytes);
  EXPECT_EQ(e.status, EventStatus::kBadPayloadLength);
  EXPECT_EQ(event_error_text(e), "impossible payload length -16777215");
  b = event_bytes(std::string("TR\0CK", 5), {1});
  e = parse_event(b.data(), b.size());
  EXPECT_EQ(e.status, EventStatus::kNulInChannel);
  EXPECT_EQ(event_error_text(e), "channel name contains a NUL byte");
  // ... but only once the channel is all there: before, the event is just cut off.
  EXPECT_EQ(parse_event(b.data(), b.size() - 1).status, EventStatus::kIncomplete);
}

TEST(EventFormat, ErrorMessagesNameTheFileAndOffset) {
  EXPECT_EQ(event_error_message("a.lcm", 0, 0, "bad event magic 0x00007879"),
            "a.lcm: bad event magic 0x00007879 at byte offset 0 (not an LCM event log)");
  const auto b = event_bytes("A", {1}, 0, 0, 0x00A1DA01);
  EXPECT_EQ(event_error_message("b.lcm", 370, 7, parse_event(b.data(), b.size())),
            "b.lcm: bad event magic 0x00a1da01 at byte offset 370 (corrupt event after 7 good events)");
}

}  // namespace
}  // namespace ssm::logger
