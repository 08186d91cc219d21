// The monitor's newest-input rule: the first input is taken, a newer or
// equally new one replaces it, an older one is refused and nothing is built.
#include "ssm/core/safety/latest_input.hpp"

#include <gtest/gtest.h>

#include "ssm/core/safety/monitor_inputs.hpp"

namespace ssm::core {
namespace {

// A tracks input with one marker track, so that the held one is recognisable.
TracksInput marked(int id) {
  TracksInput t;
  t.tracks.push_back(TrackInput{});
  t.tracks.back().id = id;
  return t;
}

TEST(LatestInput, NothingIsHeldBeforeTheFirstInput) {
  const LatestInput<TracksInput> latest;
  EXPECT_EQ(latest.get(), nullptr);
}

TEST(LatestInput, TheFirstInputIsTakenAndStampedWithItsUtime) {
  LatestInput<TracksInput> latest;
  EXPECT_TRUE(latest.offer(1'000, [] { return marked(1); }));
  ASSERT_NE(latest.get(), nullptr);
  EXPECT_EQ(latest.get()->utime, 1'000);
  EXPECT_EQ(latest.get()->tracks.at(0).id, 1);
}

TEST(LatestInput, ANewerInputReplacesTheHeldOne) {
  LatestInput<TracksInput> latest;
  latest.offer(1'000, [] { return marked(1); });
  EXPECT_TRUE(latest.offer(1'001, [] { return marked(2); }));
  EXPECT_EQ(latest.get()->utime, 1'001);
  EXPECT_EQ(latest.get()->tracks.at(0).id, 2);
}

TEST(LatestInput, AnEquallyNewInputReplacesTheHeldOne) {
  LatestInput<TracksInput> latest;
  latest.offer(1'000, [] { return marked(1); });
  EXPECT_TRUE(latest.offer(1'000, [] { return marked(2); }));
  EXPECT_EQ(latest.get()->tracks.at(0).id, 2);
}

TEST(LatestInput, AnOlderInputIsRefusedWithoutBeingBuilt) {
  LatestInput<TracksInput> latest;
  latest.offer(1'000, [] { return marked(1); });
  int built = 0;
  EXPECT_FALSE(latest.offer(999, [&] {
    ++built;
    return marked(2);
  }));
  EXPECT_EQ(built, 0);
  EXPECT_EQ(latest.get()->utime, 1'000);
  EXPECT_EQ(latest.get()->tracks.at(0).id, 1);
}

}  // namespace
}  // namespace ssm::core
