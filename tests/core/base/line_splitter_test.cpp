#include "ssm/core/base/line_splitter.hpp"

#include <gtest/gtest.h>

namespace ssm::core {
namespace {

using Lines = std::vector<std::string>;

TEST(LineSplitter, SplitsSeveralLinesPerReadAndJoinsSplitOnes) {
  LineSplitter s(64);
  EXPECT_EQ(s.feed("HELLO 1 rail7 7\nACK 1 OK\r\nSTA"), (Lines{"HELLO 1 rail7 7", "ACK 1 OK\r"}));
  EXPECT_EQ(s.buffered_bytes(), 3u);
  EXPECT_EQ(s.feed("TE 1"), Lines{});
  EXPECT_EQ(s.feed(" 2\n\n"), (Lines{"STATE 1 2", ""}));
  EXPECT_EQ(s.buffered_bytes(), 0u);
}

TEST(LineSplitter, ByteByByteGivesTheSameLines) {
  LineSplitter s(64);
  const std::string text = "A 1\nB 22\nC 333\n";
  Lines got;
  for (char c : text)
    for (auto& l : s.feed(std::string_view(&c, 1))) got.push_back(l);
  EXPECT_EQ(got, (Lines{"A 1", "B 22", "C 333"}));
}

TEST(LineSplitter, DiscardsAndCountsOversizeLinesThenRecovers) {
  LineSplitter s(8);  // 7 bytes of content + '\n'
  EXPECT_EQ(s.feed("1234567\n"), Lines{"1234567"});
  EXPECT_EQ(s.feed("12345678\nok\n"), Lines{"ok"});
  EXPECT_EQ(s.oversize_lines(), 1u);
  // An endless line across many reads: the buffer stays bounded, one count.
  for (int i = 0; i < 100; ++i) EXPECT_EQ(s.feed("xxxxxxxxxxxxxxxx"), Lines{});
  EXPECT_LE(s.buffered_bytes(), 8u);
  EXPECT_EQ(s.feed("yyy\nnext\n"), Lines{"next"});
  EXPECT_EQ(s.oversize_lines(), 2u);
}

TEST(LineSplitter, ResetDropsAPartialLine) {
  LineSplitter s(64);
  EXPECT_EQ(s.feed("half a li"), Lines{});
  s.reset();
  EXPECT_EQ(s.feed("ne\nwhole\n"), (Lines{"ne", "whole"}));
}

}  // namespace
}  // namespace ssm::core
