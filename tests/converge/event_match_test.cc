// Event matching between two time-step levels (src/converge/event_match.h): the same event is
// the same type, within the type's time window and magnitude band (src/converge/tolerances.cc).
#include "converge/event_match.h"

#include <gtest/gtest.h>

#include "converge/tolerances.h"

namespace ahcsim::converge {
namespace {

LevelEvent Stop(double t_s, double v_m_per_s) {
  return {t_s, "end_stop", "retracted stop hit at " + std::to_string(v_m_per_s) + " m/s",
          DetailMagnitude("hit at " + std::to_string(v_m_per_s) + " m/s")};
}

LevelEvent Relief(double t_s) {
  return {t_s, "relief", "relief valve opened", std::nullopt};
}

TEST(EventMatch, TheSameEventsSlightlyShiftedMatch) {
  const EventMatch m =
      MatchEvents({Stop(10.0, 0.64), Relief(12.0)}, {Stop(10.012, 0.66), Relief(11.97)});
  EXPECT_TRUE(m.ok());
  ASSERT_EQ(m.matched.size(), 2u);
  EXPECT_TRUE(m.notes.empty());
}

TEST(EventMatch, AnOnsetShiftedBeyondTheWindowIsTwoUnmatchedEvents) {
  const double window_s = EventToleranceFor("relief").time_window_s;
  const EventMatch m = MatchEvents({Relief(12.0)}, {Relief(12.0 + 1.2 * window_s)});
  EXPECT_FALSE(m.ok());
  EXPECT_TRUE(m.matched.empty());
  ASSERT_EQ(m.unmatched_coarse.size(), 1u);
  ASSERT_EQ(m.unmatched_fine.size(), 1u);
  EXPECT_DOUBLE_EQ(m.unmatched_coarse[0].time_s, 12.0);
  // Inside the window it is one event.
  EXPECT_TRUE(MatchEvents({Relief(12.0)}, {Relief(12.0 + 0.8 * window_s)}).ok());
}

TEST(EventMatch, AStopHitAtADifferentSpeedIsAMagnitudeMismatch) {
  // 0.64 against 0.90 m/s: 0.26 m/s, beyond 10% of 0.9 plus 0.05 m/s.
  const EventMatch m = MatchEvents({Stop(5.0, 0.64)}, {Stop(5.001, 0.90)});
  EXPECT_FALSE(m.ok());
  ASSERT_EQ(m.magnitude_mismatch.size(), 1u);
  EXPECT_NEAR(*m.magnitude_mismatch[0].coarse.magnitude, 0.64, 1e-12);
  EXPECT_NEAR(*m.magnitude_mismatch[0].fine.magnitude, 0.90, 1e-12);
  // 0.64 against 0.70 m/s is within the band.
  EXPECT_TRUE(MatchEvents({Stop(5.0, 0.64)}, {Stop(5.001, 0.70)}).ok());
}

TEST(EventMatch, AMissingEventIsReportedOnItsLevel) {
  const EventMatch gone = MatchEvents({Stop(5.0, 0.6), Stop(5.3, 1.2)}, {Stop(5.0, 0.6)});
  ASSERT_EQ(gone.unmatched_coarse.size(), 1u);
  EXPECT_DOUBLE_EQ(gone.unmatched_coarse[0].time_s, 5.3);
  EXPECT_TRUE(gone.unmatched_fine.empty());
  const EventMatch appeared = MatchEvents({}, {Relief(3.0)});
  ASSERT_EQ(appeared.unmatched_fine.size(), 1u);
  EXPECT_FALSE(appeared.ok());
}

TEST(EventMatch, TypesNeverMatchEachOther) {
  const EventMatch m = MatchEvents({Relief(1.0)}, {{1.0, "cavitation", "", std::nullopt}});
  EXPECT_EQ(m.unmatched_coarse.size(), 1u);
  EXPECT_EQ(m.unmatched_fine.size(), 1u);
}

TEST(EventMatch, ChatteringHitsPairWithTheirNearestPartner) {
  // Hits 30 ms apart, each moved by 4 ms: nearest-first pairing keeps them in order.
  const EventMatch m = MatchEvents({Stop(1.000, 0.6), Stop(1.030, 0.6), Stop(1.060, 0.6)},
                                   {Stop(1.004, 0.6), Stop(1.034, 0.6), Stop(1.064, 0.6)});
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m.matched.size(), 3u);
  for (const EventPair& p : m.matched) EXPECT_NEAR(p.fine.time_s - p.coarse.time_s, 0.004, 1e-12);
}

TEST(EventMatch, ACutListIsJudgedOnlyUpToItsLastListedOnset) {
  // The coarse level had 60 relief onsets but lists the first 2 (as summary.json lists the first
  // 50): a fine event after the cut may pair with an unlisted one.
  const EventMatch m =
      MatchEvents({Relief(1.0), Relief(2.0)}, {Relief(1.0), Relief(2.0), Relief(3.0)},
                  {{"relief", 60}}, {{"relief", 3}});
  EXPECT_TRUE(m.ok());
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("t = 2 s"), std::string::npos) << m.notes[0];
}

TEST(EventMatch, MagnitudeIsTheFirstNumberOfTheDetailText) {
  EXPECT_DOUBLE_EQ(*DetailMagnitude("extended stop hit at 3.9 m/s"), 3.9);
  EXPECT_DOUBLE_EQ(*DetailMagnitude("line tension 1.25e+06 N above the snap threshold"), 1.25e6);
  // "P_o" is a name, not a number.
  EXPECT_DOUBLE_EQ(*DetailMagnitude("P_o = -2.7e+07 Pa, below 0 Pa absolute"), -2.7e7);
  EXPECT_DOUBLE_EQ(*DetailMagnitude("x2 moved by .5 m"), 0.5);
  EXPECT_FALSE(DetailMagnitude("relief valve opened"));
  EXPECT_FALSE(DetailMagnitude("infinite"));
}

}  // namespace
}  // namespace ahcsim::converge
