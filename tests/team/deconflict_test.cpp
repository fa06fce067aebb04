// Separation by timing (deconflict.h): the least wait that keeps the separation, or a report.
#include "team/deconflict.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uav::team {
namespace {

TEST(Deconflict, CrossingRoutesAreSeparatedByTheLeastWaitThatKeepsTheMinimum) {
  // Perpendicular routes through the origin, 0.25 km/s, both there at 400 s. With a wait d the
  // closest approach is 0.25 d / sqrt(2): 5 km needs d >= 28.3 s, so 30 s in steps of 5 s.
  const std::vector<PlannedFlight> flights{{{{-100, 0}, {100, 0}}, 0.25, 0.0},
                                           {{{0, -100}, {0, 100}}, 0.25, 0.0}};
  const TimingResolution r = deconflictByTiming(flights, 5.0, 5.0, 600.0);
  ASSERT_TRUE(r.resolved());
  EXPECT_EQ(r.delaysS, (std::vector<double>{0.0, 30.0}));
  EXPECT_TRUE(r.unresolved.empty());
  EXPECT_NEAR(r.predicted.minimumKm, 0.25 * 30 / std::sqrt(2.0), 1e-9);
  // A wait of 25 s would not have done: the check that chose 30 is the one reported.
  const SeparationReport shorter =
      checkSeparation({predictedTrack(flights[0], 0), predictedTrack(flights[1], 25)}, 5.0);
  EXPECT_FALSE(shorter.conflicts.empty());
}

TEST(Deconflict, RoutesThatNeverMeetWaitForNothing) {
  const std::vector<PlannedFlight> flights{{{{0, 0}, {100, 0}}, 0.25, 0.0},
                                           {{{0, 20}, {100, 20}}, 0.25, 0.0}};
  const TimingResolution r = deconflictByTiming(flights, 5.0);
  EXPECT_TRUE(r.resolved());
  EXPECT_EQ(r.delaysS, (std::vector<double>{0.0, 0.0}));
}

TEST(Deconflict, HeadOnOnOneLineNoWaitResolvesAndItIsReported) {
  // Opposite ways along one line: whenever the second sets off, they meet.
  const std::vector<PlannedFlight> flights{{{{0, 0}, {100, 0}}, 0.25, 0.0},
                                           {{{100, 0}, {0, 0}}, 0.25, 0.0}};
  const TimingResolution r = deconflictByTiming(flights, 5.0, 10.0, 200.0);
  EXPECT_FALSE(r.resolved());
  EXPECT_EQ(r.unresolved, (std::vector<size_t>{1}));
  EXPECT_EQ(r.delaysS[1], 0.0);
  ASSERT_FALSE(r.predicted.conflicts.empty());
  EXPECT_NEAR(r.predicted.minimumKm, 0.0, 1e-9);
}

TEST(Deconflict, ThePredictedTrackWaitsThenFliesAtItsSpeed) {
  const TimedTrack t = predictedTrack({{{0, 0}, {30, 40}, {30, 50}}, 0.5, 100.0}, 20.0);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].timeS, 100.0);
  EXPECT_EQ(t[1].timeS, 120.0);
  EXPECT_EQ(t[1].position, t[0].position);
  EXPECT_DOUBLE_EQ(t[2].timeS, 220.0);  // 50 km at 0.5 km/s
  EXPECT_DOUBLE_EQ(t[3].timeS, 240.0);
  EXPECT_THROW(predictedTrack({{{0, 0}, {1, 1}}, 0.0, 0.0}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace uav::team
