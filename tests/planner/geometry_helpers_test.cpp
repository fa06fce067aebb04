// The refined method's small geometric pieces: detours past a disc, homotopy classes, lead-ins.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "planner/corridor/detour.h"
#include "planner/corridor/homotopy.h"
#include "planner/methods/lead_in.h"

namespace uav::planner {
namespace {

double minDistance(const Polyline& p, const Vec2& c) {
  double d = INFINITY;
  for (size_t i = 1; i < p.size(); ++i) d = std::min(d, distancePointSegment(p[i - 1], p[i], c));
  return d;
}

TEST(Detour, StraightWhenClearOnThatSideAndTangentArcTangentOtherwise) {
  const Vec2 c(0, 0);
  const double r = 10;
  // The segment from (-30, 20) to (30, 20) passes the disc with the disc on its right.
  auto right = detourPath({-30, 20}, {30, 20}, c, r, false, 0.1);
  ASSERT_TRUE(right);
  EXPECT_EQ(right->size(), 2u);
  // Kept on the left instead, the path goes round underneath.
  auto left = detourPath({-30, 20}, {30, 20}, c, r, true, 0.1);
  ASSERT_TRUE(left);
  EXPECT_GT(left->size(), 3u);
  EXPECT_GE(minDistance(*left, c), r - 1e-9) << "the circumscribed arc never cuts the disc";
  for (const Vec2& p : *left) EXPECT_LT(p.y(), 20.0 + 1e-9);

  // Straight through the middle: both sides wrap, and both lengths equal the analytic
  // tangent-arc-tangent length (2 sqrt(d^2 - r^2) + r * arc) up to the polygon's excess.
  for (bool side : {true, false}) {
    auto w = detourPath({-30, 0}, {30, 0}, c, r, side, 0.05);
    ASSERT_TRUE(w);
    const double tangent = std::sqrt(30.0 * 30.0 - r * r);
    const double arc = r * (std::numbers::pi - 2.0 * std::acos(r / 30.0));
    const double exact = 2.0 * tangent + arc;
    EXPECT_GE(polylineLength(*w), exact - 1e-9);
    EXPECT_LE(polylineLength(*w), exact * 1.001);
    EXPECT_GE(minDistance(*w, c), r - 1e-9);
  }
  EXPECT_FALSE(detourPath({1, 0}, {30, 0}, c, r, true, 0.1)) << "a start inside the circle";
}

TEST(Homotopy, TwoWaysRoundARadarAreTwoClassesAndOneWayIsOne) {
  const HomotopyChecker check({{0, 0}, {100, 0}});
  const Polyline below{{-50, 0}, {0, -20}, {50, 0}};
  const Polyline below2{{-50, 0}, {-10, -40}, {10, -30}, {50, 0}};
  const Polyline above{{-50, 0}, {0, 20}, {50, 0}};
  EXPECT_TRUE(check.sameClass(below, below2));
  EXPECT_FALSE(check.sameClass(below, above));
  EXPECT_EQ(windingNumber({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, {0, 0}), 1);
  EXPECT_EQ(windingNumber({{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}, {0, 0}), -1);
  EXPECT_EQ(windingNumber({{2, 2}, {3, 2}, {3, 3}}, {0, 0}), 0);
}

// A row of radars (its bucket grid a billionth of its length high) and ways that pass a
// million km off it: the buckets are clamped before they become ints (fuzz_planner found the
// conversion overflowing; tests/fuzz/regressions/planner/homotopy-cell-index-overflow), and the
// classes still come out right.
TEST(Homotopy, ARowOfRadarsAndWaysFarOffItAreClassedRight) {
  const HomotopyChecker check({{0, 0}, {50, 0}, {100, 0}});
  const Polyline over{{-10, 0}, {50, 1e6}, {110, 0}};
  const Polyline overHigher{{-10, 0}, {40, 3e6}, {60, 2e6}, {110, 0}};
  const Polyline under{{-10, 0}, {50, -1e6}, {110, 0}};
  EXPECT_TRUE(check.sameClass(over, overHigher));
  EXPECT_FALSE(check.sameClass(over, under));
  const Polyline farAway{{1e6, 1e6}, {2e6, 1e6}};
  const Polyline farAway2{{1e6, 1e6}, {1.5e6, 2e6}, {2e6, 1e6}};
  EXPECT_TRUE(check.sameClass(farAway, farAway2)) << "no radar between them";
}

TEST(LeadIn, StartsAlongTheHeadingTurnsWithinTheLimitAndJoinsThePath) {
  const Polyline path{{0, 0}, {100, 0}};
  const double turn = std::numbers::pi / 3.0;  // rad per km
  for (double heading : {std::numbers::pi / 2, std::numbers::pi, -2.5, 0.3}) {
    const Polyline p = withLeadIn(path, heading, turn, [](const Polyline&) { return true; });
    ASSERT_GE(p.size(), 3u);
    EXPECT_EQ(p.front(), path.front());
    EXPECT_EQ(p.back(), path.back());
    const Vec2 d = p[1] - p[0];
    EXPECT_NEAR(wrapAngle(std::atan2(d.y(), d.x()) - heading), 0.0, 1e-9)
        << "the first step follows the UAV's heading";
    EXPECT_LE(maxTurnPerKm(p), turn) << "heading " << heading;
  }
  EXPECT_EQ(withLeadIn(path, 0.0, turn, [](const Polyline&) { return true; }), path);
  EXPECT_EQ(withLeadIn(path, NAN, turn, [](const Polyline&) { return true; }), path);
}

}  // namespace
}  // namespace uav::planner

namespace uav::planner {
namespace {

// One rounding allowance for every "same point" and "inside" test of a field.
TEST(Rect, ToleranceScalesWithTheFieldAndContainsAllowsIt) {
  const Rect paper{{0, 0}, {4000, 4000}};
  EXPECT_DOUBLE_EQ(paper.tolerance(), 1e-9 * paper.diagonal());
  EXPECT_EQ(Rect({{0, 0}, {0.5, 0.5}}).tolerance(), 1e-9);  // at least 1e-9 km
  EXPECT_EQ(Rect({{0, 0}, {INFINITY, 1}}).tolerance(), 0.0);
  const double tol = paper.tolerance();
  EXPECT_FALSE(paper.contains({-tol, 10}));
  EXPECT_TRUE(paper.contains({-tol, 10}, tol));
  EXPECT_TRUE(paper.contains({4000 + tol, 4000 + tol}, tol));
  EXPECT_FALSE(paper.contains({4000 + 3 * tol, 10}, tol));
  EXPECT_FALSE(paper.contains({NAN, 10}, tol));
}

// wrapAngle's short cut within a turn either way gives remainder's result to the bit (the APF
// walks, and so the paper scenario's tracks, depend on it): at the ties, next to them, at and
// next to a whole turn, at zero of either sign, and at a million random angles of a few turns.
TEST(WrapAngle, EqualsTheRemainderItStandsForBitForBit) {
  constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
  const auto byRemainder = [&](double a) {
    a = std::remainder(a, kTwoPi);
    return a <= -kPi ? a + kTwoPi : a;
  };
  const auto same = [](double x, double y) {
    return std::signbit(x) == std::signbit(y) && (x == y || (std::isnan(x) && std::isnan(y)));
  };
  std::vector<double> angles = {0.0, -0.0, NAN, INFINITY, 1e300, -1e-300};
  for (double c : {kPi, kTwoPi, 3.0 * kPi, 2.0 * kTwoPi}) {
    for (double a : {c, std::nextafter(c, 0.0), std::nextafter(c, 10.0 * c)}) {
      angles.push_back(a);
      angles.push_back(-a);
    }
  }
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000000; ++i)
    angles.push_back((static_cast<double>(rng() >> 11) / 9007199254740992.0 - 0.5) * 6.0 * kTwoPi);
  size_t differ = 0;
  for (double a : angles) differ += !same(wrapAngle(a), byRemainder(a));
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace uav::planner
