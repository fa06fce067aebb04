// The threat sums at scale against the exact loops: every sum within the stated 1e-6 relative
// error, on uniform fields up to 20,000 threats and on clustered ones (voids between clusters are
// where the long-range part dominates), at random points and at points between threats.
#include "planner/cost/threat_sums.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/cost/edge_cost.h"
#include "planner/field_generators.h"
#include "planner/fine_cost.h"
#include "planner/planner.h"

namespace uav::planner {
namespace {

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) / 9007199254740992.0;
}

ThreatField uniformField(uint64_t seed, int radars) {
  return scaleField(seed, radars);
}

/// Threats in tight Gaussian clusters of 30 km, leaving wide voids (where the long-range part is
/// nearly all of the sum); SAM sites at two heights (two split sums).
ThreatField clusteredField(uint64_t seed, int radars, int clusters) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> spread(0.0, 30.0);
  ThreatField f;
  f.battlefield = Rect{{0.0, 0.0}, {4000.0, 4000.0}};
  std::vector<Vec2> centres;
  for (int c = 0; c < clusters; ++c)
    centres.emplace_back(4000.0 * uniform01(rng), 4000.0 * uniform01(rng));
  for (int i = 0; i < radars; ++i) {
    Radar r;
    r.position = centres[i % clusters] + Vec2(spread(rng), spread(rng));
    r.killRadius = 2.0;
    r.gain = 1e10 * std::pow(r.killRadius / 120.0, 4) * (0.5 + uniform01(rng));
    f.radars.push_back(r);
  }
  for (int i = 0; i < radars / 4; ++i) {
    SamSite s;
    s.position = centres[(7 * i) % clusters] + Vec2(spread(rng), spread(rng));
    s.relativeHeight = i % 2 == 0 ? 6.0 : 2.5;
    s.gain = 1000.0;
    f.sams.push_back(s);
  }
  return f;
}

/// Options that force the split sums, or the exact loops, whatever the field's size.
ThreatSumOptions forceSplit() {
  ThreatSumOptions o;
  o.exactUpTo = 0;
  return o;
}
ThreatSumOptions forceExact() {
  ThreatSumOptions o;
  o.exactUpTo = static_cast<size_t>(-1);
  return o;
}

struct Worst {
  double radar = 0.0, sam = 0.0;
};

/// Largest relative error of the split sums over random points and points between threats.
Worst worstError(const ThreatField& field, int points, uint64_t seed) {
  const ThreatSums split(field, forceSplit());
  const ThreatSums exact(field, forceExact());
  EXPECT_FALSE(split.exact());
  EXPECT_TRUE(exact.exact());
  std::mt19937_64 rng(seed);
  Worst w;
  for (int i = 0; i < points; ++i) {
    Vec2 q;
    if (i % 2 == 0) {
      q = {4000.0 * uniform01(rng), 4000.0 * uniform01(rng)};
    } else {  // between two threats, where Voronoi edges run: the near part dominates
      const Radar& a = field.radars[rng() % field.radars.size()];
      const Radar& b = field.radars[rng() % field.radars.size()];
      q = a.position + (0.3 + 0.4 * uniform01(rng)) * (b.position - a.position);
      if ((q - a.position).norm() > 200.0) q = a.position + Vec2(3.0, 4.0);
    }
    const double r0 = exact.radar(q), r1 = split.radar(q);
    const double s0 = exact.sam(q), s1 = split.sam(q);
    w.radar = std::max(w.radar, std::abs(r1 - r0) / r0);
    if (s0 > 0.0) w.sam = std::max(w.sam, std::abs(s1 - s0) / s0);
  }
  return w;
}

TEST(ThreatSums, SmallFieldsAreTheExactLoops) {
  const ThreatField field = uniformField(1, 40);
  const ThreatSums sums(field);
  EXPECT_TRUE(sums.exact());
  const Vec2 q(1234.5, 2345.6);
  double radar = 0.0;
  for (const Radar& r : field.radars) {
    const double d2 = (q - r.position).squaredNorm();
    radar += r.gain / (d2 * d2);
  }
  EXPECT_EQ(sums.radar(q), radar);  // bit for bit: the paper's numbers do not move
}

class UniformFields : public ::testing::TestWithParam<int> {};

TEST_P(UniformFields, EverySumWithinTheBound) {
  const ThreatField field = uniformField(100 + GetParam(), GetParam());
  const Worst w = worstError(field, 4000, 7);
  RecordProperty("radar", std::to_string(w.radar));
  RecordProperty("sam", std::to_string(w.sam));
  std::printf("N = %d: worst relative error radar %.3g, SAM %.3g\n", GetParam(), w.radar, w.sam);
  EXPECT_LE(w.radar, 1e-6);
  EXPECT_LE(w.sam, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Counts, UniformFields, ::testing::Values(1500, 5000, 20000));

TEST(ThreatSums, ClusteredFieldsWithinTheBound) {
  for (auto [radars, clusters] : {std::pair{3000, 12}, std::pair{20000, 40}}) {
    const ThreatField field = clusteredField(radars, radars, clusters);
    const Worst w = worstError(field, 4000, 11);
    std::printf("clustered N = %d in %d: worst relative error radar %.3g, SAM %.3g\n", radars,
                clusters, w.radar, w.sam);
    EXPECT_LE(w.radar, 1e-6);
    EXPECT_LE(w.sam, 1e-6);
  }
}

TEST(ThreatSums, EveryRoadmapEdgeCostWithinTheBound) {
  // The planner's edge costs at scale against segmentCost's exact loops, edge by edge, on the
  // scale fields of bench_scale, uniform and clustered.
  for (FieldLayout layout : {FieldLayout::Uniform, FieldLayout::Clustered}) {
    const ThreatField field = scaleField(21, 3000, layout);
    const Planner planner(field, PlannerParams{});
    ASSERT_FALSE(planner.threatSums().exact());
    const VoronoiRoadmap& map = planner.roadmap();
    double worstRadar = 0.0, worstSam = 0.0;
    size_t lethalMismatch = 0;
    for (size_t i = 0; i < map.edges.size(); ++i) {
      const CostParts exact =
          segmentCost(field, map.edgeStart(map.edges[i]), map.edgeEnd(map.edges[i]));
      const CostParts& fast = planner.edgeCosts()[i];
      lethalMismatch += exact.lethal != fast.lethal;
      EXPECT_EQ(exact.fuel, fast.fuel);
      if (exact.lethal) continue;
      worstRadar = std::max(worstRadar, std::abs(fast.radar - exact.radar) / exact.radar);
      worstSam = std::max(worstSam, std::abs(fast.sam - exact.sam) / exact.sam);
    }
    std::printf("%zu edges: worst relative error radar %.3g, SAM %.3g\n", map.edges.size(),
                worstRadar, worstSam);
    EXPECT_EQ(lethalMismatch, 0u);  // kill-zone tests stay exact
    EXPECT_LE(worstRadar, 1e-6);
    EXPECT_LE(worstSam, 1e-6);
  }
}

TEST(ThreatSums, ConnectorsAndTheYardstickThroughThePlannersCostModelWithinTheBound) {
  // A polyline (an APF connector's 1 km steps, a flown track) and J_fine's 1 km moves, costed
  // with the planner's CostModel at scale, against the exact loops.
  const ThreatField field = scaleField(5, 3000);
  const Planner planner(field, PlannerParams{});
  ASSERT_FALSE(planner.threatSums().exact());
  Polyline line;
  for (int i = 0; i <= 600; ++i)
    line.emplace_back(300.0 + 5.0 * i, 900.0 + 400.0 * std::sin(i / 60.0));
  const CostParts exact = polylineCost(field, planner.threatIndex(), line, 37.0);
  const CostParts fast = polylineCost(planner.costModel(), planner.threatIndex(), line, 37.0);
  EXPECT_EQ(fast.fuel, exact.fuel);
  EXPECT_EQ(fast.lethal, exact.lethal);
  EXPECT_NEAR(fast.radar, exact.radar, 1e-6 * exact.radar);
  EXPECT_NEAR(fast.sam, exact.sam, 1e-6 * exact.sam);
  const CostParts fineExact = fineCost(field, line, 37.0);
  const CostParts fineFast = fineCost(planner.costModel(), line, 37.0);
  EXPECT_NEAR(fineFast.radar, fineExact.radar, 1e-6 * fineExact.radar);
  EXPECT_NEAR(fineFast.sam, fineExact.sam, 1e-6 * fineExact.sam);
  EXPECT_EQ(fineFast.lethal, fineExact.lethal);
}

TEST(ThreatSums, OnARadarTheSumIsInfinite) {
  const ThreatField field = uniformField(3, 3000);
  const ThreatSums sums(field, forceSplit());
  EXPECT_TRUE(std::isinf(sums.radar(field.radars[17].position)));
}

TEST(ThreatSums, OutsideTheBattlefieldTheSumIsStillRight) {
  const ThreatField field = uniformField(4, 3000);
  const ThreatSums sums(field, forceSplit());
  const ThreatSums exact(field, forceExact());
  const Vec2 far(-9000.0, 12000.0);  // off the grid: summed threat by threat
  EXPECT_NEAR(sums.radar(far), exact.radar(far), 1e-9 * exact.radar(far));
}

}  // namespace
}  // namespace uav::planner
