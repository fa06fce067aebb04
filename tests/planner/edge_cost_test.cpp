#include "planner/cost/edge_cost.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uav::planner {
namespace {

ThreatField oneRadarOneSam() {
  ThreatField f;
  Radar r;
  r.position = {0.0, 100.0};
  r.killRadius = 50.0;
  r.gain = 2.0;
  f.radars.push_back(r);
  SamSite s;
  s.position = {300.0, -40.0};
  s.relativeHeight = 30.0;
  s.gain = 7.0;
  f.sams.push_back(s);
  return f;
}

TEST(EdgeCost, FuelIsLength) {
  const ThreatField f;  // no threats
  const CostParts c = segmentCost(f, {0, 0}, {300, 400});
  EXPECT_DOUBLE_EQ(c.fuel, 500.0);
  EXPECT_EQ(c.radar, 0.0);
  EXPECT_EQ(c.sam, 0.0);
  EXPECT_FALSE(c.lethal);
}

TEST(EdgeCost, RadarTermByHand) {
  // Segment from (-300, 0) to (300, 0), L = 600; sample points at x = -200, 0, 200.
  // Distances to the radar at (0, 100): sqrt(200^2+100^2) twice, and 100.
  const ThreatField f = oneRadarOneSam();
  const CostParts c = segmentCost(f, {-300, 0}, {300, 0});
  const double dSide2 = 200.0 * 200.0 + 100.0 * 100.0;  // d^2 at the 1/6 and 5/6 points
  const double expected = 600.0 / 3.0 * 2.0 * (2.0 / (dSide2 * dSide2) + 1.0 / std::pow(100.0, 4));
  EXPECT_NEAR(c.radar, expected, 1e-15 * expected + 1e-300);
  EXPECT_FALSE(c.lethal);  // closest approach 100 km > r0 = 50 km
}

TEST(EdgeCost, SamTermByHand) {
  // Sample points (-200,0), (0,0), (200,0); site at (300,-40), dh = 30: slant distance
  // sqrt(ground^2 + dh^2).
  const ThreatField f = oneRadarOneSam();
  const CostParts c = segmentCost(f, {-300, 0}, {300, 0});
  double expected = 0.0;
  for (double x : {-200.0, 0.0, 200.0}) {
    const double ground2 = (x - 300.0) * (x - 300.0) + 40.0 * 40.0;
    expected += 7.0 * 30.0 / std::sqrt(ground2 + 30.0 * 30.0);
  }
  EXPECT_NEAR(c.sam, expected, 1e-12 * expected);
}

TEST(EdgeCost, WeightedCombinesPerEquationFour) {
  const ThreatField f = oneRadarOneSam();
  const CostParts c = segmentCost(f, {-300, 0}, {300, 0});
  for (double k : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_DOUBLE_EQ(c.weighted(k), k * (c.radar + c.sam) + (1.0 - k) * c.fuel);
  }
}

TEST(EdgeCost, KillZoneBetweenSamplePointsIsStillInfinite) {
  // The radar sits between the 1/2 and 5/6 sample points, 10 km off the segment; r0 = 20 km.
  // Every sample point is farther than r0, yet the segment itself crosses the kill zone.
  ThreatField f;
  Radar r;
  r.position = {0.0, 10.0};
  r.killRadius = 20.0;
  f.radars.push_back(r);
  const Vec2 a{-100, 0}, b{140, 0};  // samples at x = -60, 20, 100: all > 20 km from (0, 10)
  for (double frac : kSampleFractions) ASSERT_GT(((a + frac * (b - a)) - r.position).norm(), 20.0);
  const CostParts c = segmentCost(f, a, b);
  EXPECT_TRUE(c.lethal);
  EXPECT_TRUE(std::isinf(c.threat()));
  EXPECT_TRUE(std::isinf(c.weighted(0.0)));  // infinite even when k ignores threats
  EXPECT_TRUE(std::isinf(c.weighted(1.0)));
}

TEST(EdgeCost, PolylineOfOnePieceEqualsSegment) {
  const ThreatField f = oneRadarOneSam();
  const Polyline line{{-300, 0}, {0, 0}, {300, 0}};
  const CostParts a = polylineCost(f, line, 1000.0);
  const CostParts b = segmentCost(f, {-300, 0}, {300, 0});
  EXPECT_NEAR(a.fuel, b.fuel, 1e-9);
  EXPECT_NEAR(a.radar, b.radar, 1e-12 * b.radar);
  EXPECT_NEAR(a.sam, b.sam, 1e-12 * b.sam);
}

TEST(EdgeCost, PolylineInPiecesSumsTheirSegments) {
  // A straight 600 km line in 200 km pieces costs like three 200 km edges.
  const ThreatField f = oneRadarOneSam();
  Polyline line;
  for (int x = -300; x <= 300; x += 1) line.push_back({double(x), 0.0});  // 1 km steps
  const CostParts a = polylineCost(f, line, 200.0);
  CostParts b;
  for (double x0 : {-300.0, -100.0, 100.0}) b += segmentCost(f, {x0, 0}, {x0 + 200.0, 0});
  EXPECT_NEAR(a.fuel, 600.0, 1e-9);
  EXPECT_NEAR(a.radar, b.radar, 1e-9 * b.radar);
  EXPECT_NEAR(a.sam, b.sam, 1e-9 * b.sam);
}

}  // namespace
}  // namespace uav::planner
