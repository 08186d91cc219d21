#include "ssm/logger/channel_filter.hpp"

#include <gtest/gtest.h>

namespace ssm::logger {
namespace {

TEST(ChannelFilter, RegexesMatchWholeNames) {
  const ChannelFilter all;
  EXPECT_TRUE(all.accepts("ANYTHING"));
  const ChannelFilter scans("SCAN_.*");
  EXPECT_TRUE(scans.accepts("SCAN_A"));
  EXPECT_FALSE(scans.accepts("MY_SCAN_A"));  // whole-name match, like LCM subscriptions
  const ChannelFilter partial("SCAN");
  EXPECT_FALSE(partial.accepts("SCAN_A"));
  const ChannelFilter some("SCAN_.*|TRACKS.*", "SCAN_B|TRACKS_PCL");
  EXPECT_TRUE(some.accepts("SCAN_A"));
  EXPECT_FALSE(some.accepts("SCAN_B"));
  EXPECT_TRUE(some.accepts("TRACKS"));
  EXPECT_FALSE(some.accepts("TRACKS_PCL"));
  EXPECT_FALSE(some.accepts("HEALTH"));
  EXPECT_FALSE(some.accepts("SCAN_B"));  // cached answer is the same
  const ChannelFilter no_health("", "HEALTH");
  EXPECT_FALSE(no_health.accepts("HEALTH"));
  EXPECT_TRUE(no_health.accepts("HEALTH_SIM"));
}

TEST(ChannelFilter, BadRegexNamesTheFlag) {
  try {
    ChannelFilter f("SCAN_(");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--channels 'SCAN_(' is not a valid regex", 0), 0u) << e.what();
  }
  EXPECT_THROW(ChannelFilter("", "[x"), std::invalid_argument);
}

TEST(ChannelRemap, MapsExactNamesOnly) {
  const ChannelRemap remap({"TRACKS=TRACKS_OLD", "SCAN_A=SCAN_LEFT"});
  EXPECT_EQ(remap.size(), 2u);
  EXPECT_EQ(remap.apply("TRACKS"), "TRACKS_OLD");
  EXPECT_EQ(remap.apply("SCAN_A"), "SCAN_LEFT");
  EXPECT_EQ(remap.apply("TRACKS_PCL"), "TRACKS_PCL");
  EXPECT_EQ(ChannelRemap().apply("X"), "X");
}

TEST(ChannelRemap, RejectsMalformedItems) {
  for (const char* bad : {"TRACKS", "=X", "X=", "A=B=C"}) EXPECT_THROW(ChannelRemap({bad}), std::invalid_argument) << bad;
  EXPECT_THROW(ChannelRemap({"A=B", "A=C"}), std::invalid_argument);
}

}  // namespace
}  // namespace ssm::logger
