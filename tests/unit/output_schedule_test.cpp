// Output times and sampling clocks (core/output_schedule.hpp): listed times, intervals and the end merged without
// near-duplicates; samples due at interval multiples despite round-off, missed ones skipped, never in the past.
#include "core/output_schedule.hpp"

#include <gtest/gtest.h>

#include "support/scenes.hpp"

namespace swesph {
namespace {

Scene scene_with(double duration_s, std::vector<double> times_s, double interval_s) {
  Scene scene = testing::dam_break_scene(10.0, 5.0, 1.0, 0.5, 200);
  scene.duration_s = duration_s;
  scene.output.times_s = std::move(times_s);
  scene.output.interval_s = interval_s;
  return scene;
}

TEST(RecordTimes, ListedTimesWinOverNearbyIntervalMultiples) {
  // 3 x 0.1 = 0.30000000000000004: one record at the listed 0.3, not two a few 1e-17 s apart.
  EXPECT_EQ(record_times(scene_with(0.5, {0.3}, 0.1)), (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5}));
}

TEST(RecordTimes, TheEndIsAlwaysARecordAndNeverRepeated) {
  EXPECT_EQ(record_times(scene_with(0.3, {}, 0.1)), (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
  EXPECT_EQ(record_times(scene_with(1.0, {0.25}, 0.0)), (std::vector<double>{0.25, 1.0}));
  EXPECT_EQ(record_times(scene_with(1.0, {1.0}, 0.4)), (std::vector<double>{0.0, 0.4, 0.8, 1.0}));
}

TEST(SampleClock, DueAtIntervalMultiplesDespiteRoundOff) {
  SampleClock clock(0.1);
  EXPECT_TRUE(clock.due(0.0));
  clock.take(0.0);
  EXPECT_FALSE(clock.due(0.05));
  clock.take(0.1);
  clock.take(0.2);
  EXPECT_TRUE(clock.due(0.3)) << "0.3 is the third multiple although 3 x 0.1 > 0.3";
}

TEST(SampleClock, SampleTakenLateSkipsTheMissedTimes) {
  SampleClock clock(1.0);
  clock.take(0.0);
  clock.take(3.4);  // a long step: 1, 2 and 3 s were passed
  EXPECT_DOUBLE_EQ(clock.next_s(), 4.0);
  EXPECT_DOUBLE_EQ(clock.last_taken_s(), 3.4);
}

TEST(SampleClock, FirstDueIndexDelaysTheFirstSample) {
  const SampleClock clock(0.5, 1);
  EXPECT_FALSE(clock.due(0.0));
  EXPECT_TRUE(clock.due(0.5));
  EXPECT_FALSE(clock.taken_any());
}

}  // namespace
}  // namespace swesph
