#include "planner/cost/threat_density.h"

#include <gtest/gtest.h>

#include <random>

#include "planner/fine_cost.h"
#include "random_field.h"

namespace uav::planner {
namespace {

// The density's integral along a segment is the fine yardstick's threat in the limit of short
// moves: 3-point Gauss on pieces of 1 km against 1 km moves costed by the paper's rule.
TEST(ThreatDensity, ItsIntegralIsTheFineYardstick) {
  const ThreatField f = testing::randomField(3, 12, 4);
  const double piece = 300.0;
  const ThreatDensity d(f, piece);
  std::mt19937_64 rng(3);
  int checked = 0;
  while (checked < 20) {
    const Vec2 a = testing::randomFreePoint(f, rng), b = testing::randomFreePoint(f, rng);
    if (f.radarMargin(a, b) <= 0.0) continue;
    const CostParts integral = d.segment(a, b, 1.0);
    const CostParts fine = fineCost(f, {a, b}, piece, 0.25);
    EXPECT_NEAR(integral.radar, fine.radar, 2e-3 * fine.radar);
    EXPECT_NEAR(integral.sam, fine.sam, 2e-3 * fine.sam);
    EXPECT_DOUBLE_EQ(integral.fuel, (b - a).norm());
    ++checked;
  }
}

TEST(ThreatDensity, GradientMatchesFiniteDifferences) {
  for (int n : {10, 400}) {  // exact sums, and the near/far split
    const ThreatField f = testing::randomField(5, n, n / 4, 1000.0, 5.0, 15.0);
    const ThreatDensity d(f, 100.0);
    EXPECT_EQ(d.splitKm() > 0.0, n > 64);
    std::mt19937_64 rng(9);
    for (int i = 0; i < 50; ++i) {
      const Vec2 p = testing::randomFreePoint(f, rng);
      const DensityValue v = d.at(p, true);
      const double h = 1e-4;
      const double gx = (d.at(p + Vec2(h, 0)).threat() - d.at(p - Vec2(h, 0)).threat()) / (2 * h);
      const double gy = (d.at(p + Vec2(0, h)).threat() - d.at(p - Vec2(0, h)).threat()) / (2 * h);
      const double scale = v.gradient.norm() + 1e-6 * v.threat();
      EXPECT_NEAR(v.gradient.x(), gx, 1e-4 * scale);
      EXPECT_NEAR(v.gradient.y(), gy, 1e-4 * scale);
    }
  }
}

// The split (near exact + far grid) against the exact sums: within 0.2 % everywhere outside the
// kill zones, on fields of 100 to 3,000 threats at the density of a 1,000-radar field.
TEST(ThreatDensity, TheNearFarSplitStaysWithinTwoTenthsOfAPercentOfTheExactSum) {
  for (int n : {100, 1000, 3000}) {
    const double r = 10.0 * std::sqrt(1000.0 / n);
    const ThreatField f = testing::randomField(11, n, n / 4, 1000.0, 0.6 * r, 1.4 * r);
    const ThreatDensity d(f, 50.0);
    ASSERT_GT(d.splitKm(), 0.0);
    std::mt19937_64 rng(n);
    double worst = 0.0;
    for (int i = 0; i < 3000; ++i) {
      const Vec2 p = testing::randomFreePoint(f, rng);
      const double exact = d.exactAt(p).threat();
      worst = std::max(worst, std::abs(d.at(p).threat() - exact) / exact);
    }
    EXPECT_LT(worst, 2e-3) << n << " threats";
  }
}

}  // namespace
}  // namespace uav::planner
