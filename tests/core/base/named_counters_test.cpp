// NamedCounters: the sessions' event counts by name.
#include "ssm/core/base/named_counters.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using ssm::core::NamedCounters;

TEST(NamedCounters, ANameNeverCountedReadsZeroAndIsNotListed) {
  const NamedCounters c;
  EXPECT_EQ(c.get("rtde_timeouts"), 0u);
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.begin(), c.end());
}

TEST(NamedCounters, CountsAddUpPerNameAndListInNameOrder) {
  NamedCounters c;
  c.add("timeouts");
  c.add("bad_lines", 3);
  c.add("timeouts");
  c.add("acks_lost", 0);   // counted zero times: listed, with 0
  EXPECT_EQ(c.get("timeouts"), 2u);
  EXPECT_EQ(c.get("bad_lines"), 3u);
  std::vector<std::string> names;
  for (const auto& [name, n] : c) names.push_back(name + "=" + std::to_string(n));
  EXPECT_EQ(names, (std::vector<std::string>{"acks_lost=0", "bad_lines=3", "timeouts=2"}));
}
