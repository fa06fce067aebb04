// Simultaneous attack (arrival.h): the UAVs a target requires arrive within the window, each
// within its speed range, holding circles flown only where slowing down is not enough.
#include "team/arrival.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace uav::team {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Arrival, EqualWaysArriveTogetherAtTopSpeed) {
  const Synchronised s = synchroniseArrivals({{100, 0.1, 0.25, 1}, {100, 0.1, 0.25, 1}}, 0.0);
  ASSERT_TRUE(s.found);
  EXPECT_DOUBLE_EQ(s.commonS, 400.0);
  EXPECT_EQ(s.spreadS, 0.0);
  for (const ArrivalTiming& t : s.uavs) {
    EXPECT_DOUBLE_EQ(t.speed, 0.25);
    EXPECT_EQ(t.holdingCircles, 0);
  }
}

TEST(Arrival, AnEarlyUavSlowsDownWhenItsRangeAllows) {
  const Synchronised s = synchroniseArrivals({{100, 0.1, 0.25, 1}, {50, 0.1, 0.25, 1}}, 0.0);
  ASSERT_TRUE(s.found);
  EXPECT_DOUBLE_EQ(s.commonS, 400.0);
  EXPECT_DOUBLE_EQ(s.uavs[1].speed, 50.0 / 400.0);
  EXPECT_EQ(s.uavs[1].holdingCircles, 0);
  EXPECT_DOUBLE_EQ(s.uavs[1].arrivalS, 400.0);
}

TEST(Arrival, AMuchEarlierUavFliesTheFewestHoldingCirclesThatLetItArriveInTime) {
  // B flies 10 km, at no less than 0.2 km/s: within 400 s it must fly 80 to 100 km, so six
  // circles of 2 km (75.4 km more) and 85.4 km at 0.2135 km/s.
  const Synchronised s = synchroniseArrivals({{100, 0.2, 0.25, 2}, {10, 0.2, 0.25, 2}}, 0.0);
  ASSERT_TRUE(s.found);
  EXPECT_DOUBLE_EQ(s.commonS, 400.0);
  EXPECT_EQ(s.uavs[1].holdingCircles, 6);
  EXPECT_NEAR(s.uavs[1].speed, (10 + 6 * 4 * kPi) / 400.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.uavs[1].arrivalS, 400.0);
}

TEST(Arrival, FixedSpeedsMeetWithinAWindowAndNotWithoutOne) {
  // Both at 0.25 km/s exactly; B's arrivals with k circles of 1 km are 40 + 25.13 k s.
  const std::vector<Approach> fixed{{100, 0.25, 0.25, 1}, {10, 0.25, 0.25, 1}};
  const Synchronised within = synchroniseArrivals(fixed, 10.0);
  ASSERT_TRUE(within.found);
  EXPECT_DOUBLE_EQ(within.commonS, 400.0);
  EXPECT_EQ(within.uavs[1].holdingCircles, 14);
  EXPECT_LE(within.spreadS, 10.0);
  EXPECT_NEAR(within.uavs[1].arrivalS, (10 + 14 * 2 * kPi) / 0.25, 1e-9);
  // Without a window the two lattices of arrivals (400 + 25.13 j, 40 + 25.13 k) never meet.
  const Synchronised exact = synchroniseArrivals(fixed, 0.0, 5000.0);
  EXPECT_FALSE(exact.found);
  EXPECT_NE(exact.reason.find("no common arrival"), std::string::npos) << exact.reason;
}

TEST(Arrival, SeededTeamsKeepTheWindowTheirSpeedRangesAndTheirCircles) {
  std::mt19937 rng(11);
  auto unit = [&] { return rng() / 4294967296.0; };
  for (int i = 0; i < 500; ++i) {
    std::vector<Approach> team;
    for (int u = 0, n = 1 + i % 4; u < n; ++u) {
      const double lo = 0.1 + 0.15 * unit();
      team.push_back({500 * unit(), lo, lo * (1 + unit()), 0.5 + 3 * unit()});
    }
    const double window = 60 * unit();
    const Synchronised s = synchroniseArrivals(team, window);
    ASSERT_TRUE(s.found) << i << ": " << s.reason;
    double earliest = 0.0, last = 0.0;
    for (size_t u = 0; u < team.size(); ++u) {
      const Approach& a = team[u];
      const ArrivalTiming& t = s.uavs[u];
      earliest = std::max(earliest, a.lengthKm / a.maxSpeed);
      last = std::max(last, t.arrivalS);
      EXPECT_GE(t.speed, a.minSpeed * (1 - 1e-12)) << i;
      EXPECT_LE(t.speed, a.maxSpeed * (1 + 1e-12)) << i;
      EXPECT_NEAR(t.arrivalS * t.speed, a.lengthKm + t.holdingCircles * 2 * kPi * a.turnRadiusKm,
                  1e-9 * std::max(1.0, a.lengthKm))
          << i;
      EXPECT_GE(t.arrivalS, s.commonS - window - 1e-9) << i;
    }
    EXPECT_DOUBLE_EQ(s.commonS, last) << i;
    EXPECT_GE(s.commonS, earliest * (1 - 1e-12)) << i;
    EXPECT_LE(s.spreadS, window + 1e-9) << i;
  }
}

TEST(Arrival, BadSpeedsLengthsOrWindowsAreRefused) {
  EXPECT_THROW(synchroniseArrivals({{10, 0.0, 0.25, 1}}, 0), std::invalid_argument);
  EXPECT_THROW(synchroniseArrivals({{10, 0.3, 0.25, 1}}, 0), std::invalid_argument);
  EXPECT_THROW(synchroniseArrivals({{NAN, 0.2, 0.25, 1}}, 0), std::invalid_argument);
  EXPECT_THROW(synchroniseArrivals({{10, 0.2, 0.25, -1}}, 0), std::invalid_argument);
  EXPECT_THROW(synchroniseArrivals({{10, 0.2, 0.25, 1}}, -1), std::invalid_argument);
  EXPECT_TRUE(synchroniseArrivals({}, 0).found);
}

}  // namespace
}  // namespace uav::team
