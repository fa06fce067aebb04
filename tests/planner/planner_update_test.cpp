// Threat changes applied in place (Planner::apply at scale) against a planner built from the
// changed field: the same Voronoi edges, costs within the sums' bound, the same kill-zone
// verdicts and the same plans; and on small fields a rebuild that is bit-identical.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "graph_arcs.h"
#include "planner/field_generators.h"
#include "planner/planner.h"

namespace uav::planner {
namespace {

constexpr double kBound = 1e-6;  // ThreatSumOptions::relativeError

/// A roadmap edge by what it is, not by its ids: its two generators and its end points.
using EdgeKey = std::tuple<uint32_t, uint32_t, double, double, double, double>;

std::map<EdgeKey, size_t> edgesByGeometry(const Planner& p) {
  std::map<EdgeKey, size_t> out;
  const VoronoiRoadmap& m = p.roadmap();
  for (size_t i = 0; i < m.edges.size(); ++i) {
    Vec2 a = m.edgeStart(m.edges[i]), b = m.edgeEnd(m.edges[i]);
    if (std::tie(b.x(), b.y()) < std::tie(a.x(), a.y())) std::swap(a, b);
    const EdgeKey k{m.edges[i].generatorA, m.edges[i].generatorB, a.x(), a.y(), b.x(), b.y()};
    EXPECT_TRUE(out.emplace(k, i).second) << "edge " << i << " twice";
  }
  return out;
}

double relative(double x, double y) {
  if (x == y) return 0.0;
  return std::abs(x - y) / std::max(std::abs(y), 1e-300);
}

/// The planner's search graph, patched change by change, is the one built from its roadmap and
/// edge costs as they are now: the same arcs in the same order.
void expectTheGraphOfItsEdges(const Planner& p) {
  const VoronoiRoadmap& m = p.roadmap();
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  std::vector<double> weights;
  for (size_t i = 0; i < m.edges.size(); ++i) {
    ends.emplace_back(m.edges[i].a, m.edges[i].b);
    weights.push_back(p.edgeCosts()[i].weighted(p.params().k));
  }
  const Graph built(static_cast<uint32_t>(m.nodes.size()), ends, weights);
  EXPECT_TRUE(testing::arcLists(p.graph()) == testing::arcLists(built));
}

/// Same edges (exactly: the same generators and end points, computed by the same code), costs
/// within the bound (each the threat's exact term plus the split sums, against the split sums
/// of a new grid), the same lethal verdicts; and the updated planner's graph that of its edges.
void expectSameRoadmap(const Planner& updated, const Planner& rebuilt) {
  ASSERT_FALSE(rebuilt.threatSums().exact()) << "the test field must be summed at scale";
  expectTheGraphOfItsEdges(updated);
  const auto u = edgesByGeometry(updated), r = edgesByGeometry(rebuilt);
  ASSERT_EQ(u.size(), r.size());
  double worstRadar = 0.0, worstSam = 0.0;
  size_t lethalMismatches = 0;
  for (const auto& [key, ri] : r) {
    const auto it = u.find(key);
    if (it == u.end()) {
      for (const auto& [k2, i2] : u)
        if (std::get<0>(k2) == std::get<0>(key) && std::get<1>(k2) == std::get<1>(key))
          ADD_FAILURE() << "same generators: " << std::get<2>(k2) << "," << std::get<3>(k2) << " "
                        << std::get<4>(k2) << "," << std::get<5>(k2) << " vs " << std::get<2>(key)
                        << "," << std::get<3>(key) << " " << std::get<4>(key) << ","
                        << std::get<5>(key);
    }
    ASSERT_NE(it, u.end()) << "rebuilt edge " << ri << " (generators " << std::get<0>(key) << ", "
                           << std::get<1>(key) << ") missing after the update";
    const CostParts& cu = updated.edgeCosts()[it->second];
    const CostParts& cr = rebuilt.edgeCosts()[ri];
    EXPECT_EQ(cu.fuel, cr.fuel);
    if (cu.lethal != cr.lethal) ++lethalMismatches;
    if (!cr.lethal) {
      worstRadar = std::max(worstRadar, relative(cu.radar, cr.radar));
      worstSam = std::max(worstSam, relative(cu.sam, cr.sam));
    }
  }
  EXPECT_EQ(lethalMismatches, 0u);
  // Both are within kBound of the exact sums, so of each other within twice that.
  EXPECT_LE(worstRadar, 2 * kBound);
  EXPECT_LE(worstSam, 2 * kBound);
  EXPECT_EQ(updated.safeEdgeCount(), rebuilt.safeEdgeCount());
  EXPECT_NEAR(updated.costPieceLength(), rebuilt.costPieceLength(),
              1e-12 * rebuilt.costPieceLength());
}

/// The same plan: status, path point by point (node ids differ, geometry must not), cost.
void expectSamePlan(const Planner& updated, const Planner& rebuilt, const Vec2& from,
                    const Vec2& to) {
  const Plan pu = updated.plan({from, to}), pr = rebuilt.plan({from, to});
  ASSERT_EQ(pu.status, pr.status);
  if (pr.status != PlanStatus::Found) return;
  const Polyline& a = pu.path;
  const Polyline& b = pr.path;
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  EXPECT_LE(worst, 1e-6) << "km";
  EXPECT_LE(relative(pu.total, pr.total), 2 * kBound);
}

ThreatChange popUp(const Radar& r) {
  ThreatChange c;
  c.kind = ThreatChange::Kind::AddRadar;
  c.radar = r;
  return c;
}
ThreatChange popUp(const SamSite& s) {
  ThreatChange c;
  c.kind = ThreatChange::Kind::AddSam;
  c.sam = s;
  return c;
}
ThreatChange withdraw(const std::string& id) {
  ThreatChange c;
  c.kind = ThreatChange::Kind::Remove;
  c.id = id;
  return c;
}

Radar radarAt(const Vec2& p, double killRadius, const std::string& id) {
  Radar r;
  r.id = id;
  r.position = p;
  r.killRadius = killRadius;
  r.gain = 1.0e10 * std::pow(killRadius / 120.0, 4);
  return r;
}

const Vec2 kStart(200.0, 200.0), kGoal(3800.0, 3800.0);

class PlannerUpdate : public ::testing::TestWithParam<FieldLayout> {};

TEST_P(PlannerUpdate, PopUpRadarEqualsRebuild) {
  Planner p(scaleField(7, 3000, GetParam()), {});
  // Inside the field, over a kill zone's edge, and outside the threats' hull (a new ray).
  for (const auto& r : {radarAt({1900.0, 2100.0}, 35.0, "P1"),
                        radarAt(p.field().radars[10].position + Vec2(20.0, 5.0), 30.0, "P2"),
                        radarAt({30.0, 3900.0}, 20.0, "P3")}) {
    const ThreatUpdate done = p.apply({popUp(r)});
    EXPECT_EQ(done.updates, 1);
    EXPECT_EQ(done.rebuilds, 0);
    const Planner rebuilt(p.field(), p.params());
    expectSameRoadmap(p, rebuilt);
    expectSamePlan(p, rebuilt, kStart, kGoal);
  }
}

TEST_P(PlannerUpdate, WithdrawnThreatsEqualRebuild) {
  Planner p(scaleField(11, 3000, GetParam()), {});
  // A radar in the middle of the list (the last one takes its place, the SAM indices shift),
  // the last radar, a SAM site, and a radar on the threats' hull.
  size_t hullRadar = 0;
  for (size_t i = 0; i < p.field().radars.size(); ++i)
    if (p.field().radars[i].position.x() < p.field().radars[hullRadar].position.x()) hullRadar = i;
  const std::vector<std::string> ids = {p.field().radars[1234].id, p.field().radars.back().id,
                                        p.field().sams[100].id, p.field().radars[hullRadar].id};
  for (const std::string& id : ids) {
    const ThreatUpdate done = p.apply({withdraw(id)});
    EXPECT_EQ(done.updates, 1) << id;
    const Planner rebuilt(p.field(), p.params());
    expectSameRoadmap(p, rebuilt);
    expectSamePlan(p, rebuilt, kStart, kGoal);
  }
}

TEST_P(PlannerUpdate, ManyChangesInARowEqualRebuild) {
  Planner p(scaleField(3, 2500, GetParam()), {});
  std::mt19937_64 rng(5);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) / 9007199254740992.0);
  };
  std::vector<ThreatChange> changes;
  for (int k = 0; k < 30; ++k) {
    const uint64_t what = rng() % 3;
    if (what == 0) {
      changes.push_back(popUp(radarAt({uniform(300, 3700), uniform(300, 3700)}, uniform(15, 45),
                                      "N" + std::to_string(k))));
    } else if (what == 1) {
      SamSite s;
      s.id = "M" + std::to_string(k);
      s.position = {uniform(300, 3700), uniform(300, 3700)};
      s.relativeHeight = k % 2 ? 6.0 : 4.0;  // 4 km: a height no group has (summed exactly)
      s.gain = 1000.0;
      changes.push_back(popUp(s));
    } else {
      changes.push_back(withdraw(p.field().radars[rng() % 2000].id));
    }
  }
  const ThreatUpdate done = p.apply(changes);
  EXPECT_EQ(done.updates, 30);
  EXPECT_EQ(p.threatSums().changes(), 30u);
  const Planner rebuilt(p.field(), p.params());
  expectSameRoadmap(p, rebuilt);
  expectSamePlan(p, rebuilt, kStart, kGoal);
  expectSamePlan(p, rebuilt, {3800.0, 200.0}, {200.0, 3800.0});
}

INSTANTIATE_TEST_SUITE_P(Layouts, PlannerUpdate,
                         ::testing::Values(FieldLayout::Uniform, FieldLayout::Clustered));

/// A radar's exact share of edge [a, b], as the planner adds it (the paper's three points).
double radarShareOf(const Radar& r, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  double sum = 0.0;
  for (double f : kSampleFractions) sum += radarTerm(r, a + f * ab);
  return ab.norm() / 3.0 * sum;
}

// On a dense field a radar changed in place reaches a part of it: an edge within its reach
// gains the radar's exact term, one beyond keeps its cost, and the term it did not gain is at
// most Planner::kFarShare of that cost.
TEST(PlannerUpdateReach, EdgesBeyondARadarsReachKeepTheirCostWithinItsShare) {
  Planner p(scaleField(13, 20000), {});
  const Radar r = radarAt({300.0, 300.0}, 12.0, "CORNER");
  const auto before = edgesByGeometry(p);
  const std::vector<CostParts> was = p.edgeCosts();
  ASSERT_EQ(p.apply({popUp(r)}).updates, 1);
  size_t kept = 0, gained = 0;
  const VoronoiRoadmap& m = p.roadmap();
  for (const auto& [key, i] : edgesByGeometry(p)) {
    const auto it = before.find(key);
    const Vec2 a = m.edgeStart(m.edges[i]), b = m.edgeEnd(m.edges[i]);
    // New edges, and the edges around the radar's cell (costed anew), are not in question.
    if (it == before.end() || distancePointSegment(a, b, r.position) < 200.0) continue;
    const CostParts& then = was[it->second];
    const CostParts& now = p.edgeCosts()[i];
    if (then.lethal) continue;
    const double share = radarShareOf(r, a, b);
    if (now.radar == then.radar) {
      ++kept;
      EXPECT_LE(share, Planner::kFarShare * then.radar) << "edge " << i;
    } else {
      ++gained;
      EXPECT_EQ(now.radar, then.radar + share) << "edge " << i;
    }
  }
  EXPECT_GT(kept, before.size() / 4) << "the radar reached nearly every edge";
  EXPECT_GT(gained, 100u);
}

// Radars added and withdrawn in place on that dense field, some far from each other, against a
// planner built from the changed field: within the bound, with the same graph and plans.
TEST(PlannerUpdateReach, ChangesWithinTheirReachEqualRebuild) {
  Planner p(scaleField(17, 20000), {});
  const auto nearest = [&](const Vec2& q) {
    size_t best = 0;
    for (size_t i = 0; i < p.field().radars.size(); ++i)
      if ((p.field().radars[i].position - q).norm() < (p.field().radars[best].position - q).norm())
        best = i;
    return p.field().radars[best].id;
  };
  const std::vector<ThreatChange> changes = {
      popUp(radarAt({300.0, 3700.0}, 12.0, "NW")), withdraw(nearest({3700.0, 300.0})),
      popUp(radarAt({2000.0, 2000.0}, 20.0, "MID")), withdraw(nearest({300.0, 3650.0})),
      popUp(radarAt({3700.0, 3700.0}, 12.0, "NE"))};
  EXPECT_EQ(p.apply(changes).updates, 5);
  const Planner rebuilt(p.field(), p.params());
  expectSameRoadmap(p, rebuilt);
  expectSamePlan(p, rebuilt, kStart, kGoal);
  expectSamePlan(p, rebuilt, {3800.0, 200.0}, {200.0, 3800.0});
}

TEST(PlannerUpdateDuplicates, AThreatOnAnotherOnesPositionChangesNoEdge) {
  Planner p(scaleField(2, 2000), {});
  const size_t edges = p.roadmap().edges.size();
  Radar twin = radarAt(p.field().radars[50].position, 10.0, "TWIN");
  p.apply({popUp(twin)});
  EXPECT_EQ(p.roadmap().edges.size(), edges);
  {
    SCOPED_TRACE("twin added");
    expectSameRoadmap(p, Planner(p.field(), p.params()));
  }
  // Withdrawing the original leaves the twin as the generator there (same edges again).
  p.apply({withdraw(p.field().radars[50].id)});
  EXPECT_EQ(p.roadmap().edges.size(), edges);
  expectSameRoadmap(p, Planner(p.field(), p.params()));
}

TEST(PlannerUpdateRebuilds, AfterEnoughChangesInPlaceEverythingIsRebuilt) {
  Planner p(scaleField(4, 1500), {});
  std::vector<ThreatChange> changes;
  for (size_t k = 0; k < Planner::kChangesBeforeRebuild; ++k)
    changes.push_back(popUp(radarAt({500.0 + 40.0 * k, 1000.0}, 5.0, "Q" + std::to_string(k))));
  const ThreatUpdate done = p.apply(changes);
  EXPECT_EQ(done.rebuilds, 1);
  EXPECT_EQ(done.updates, static_cast<int>(Planner::kChangesBeforeRebuild) - 1);
  EXPECT_EQ(p.threatSums().changes(), 0u);  // fresh sums
}

TEST(PlannerUpdateSmallFields, RebuildIsBitIdenticalToANewPlanner) {
  ThreatField f = scaleField(9, 200);
  Planner p(f, {});
  const Radar r = radarAt({2000.0, 2000.0}, 60.0, "POP");
  const ThreatUpdate done = p.apply({popUp(r), withdraw(f.radars[3].id), withdraw("no-such")});
  EXPECT_EQ(done.rebuilds, 1);
  EXPECT_EQ(done.updates, 0);
  EXPECT_EQ(done.unknown, 1);
  f.radars.push_back(r);
  f.radars.erase(f.radars.begin() + 3);  // removed in place, order kept
  const Planner fresh(f, {});
  ASSERT_EQ(p.field().radars.size(), fresh.field().radars.size());
  for (size_t i = 0; i < f.radars.size(); ++i) EXPECT_EQ(p.field().radars[i].id, f.radars[i].id);
  ASSERT_EQ(p.roadmap().edges.size(), fresh.roadmap().edges.size());
  for (size_t i = 0; i < fresh.edgeCosts().size(); ++i) {
    EXPECT_EQ(p.roadmap().edges[i].a, fresh.roadmap().edges[i].a);
    EXPECT_EQ(p.edgeCosts()[i].radar, fresh.edgeCosts()[i].radar);  // bit for bit
    EXPECT_EQ(p.edgeCosts()[i].sam, fresh.edgeCosts()[i].sam);
  }
}

}  // namespace
}  // namespace uav::planner
