#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "planner/roadmap/voronoi_roadmap.h"
#include "planner/roadmap/voronoi_updater.h"
#include "random_field.h"

namespace uav::planner {
namespace {

ThreatField radarsAt(std::initializer_list<Vec2> points, double size = 1000.0) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {size, size}};
  int i = 0;
  for (const Vec2& p : points) f.radars.push_back(Radar{"R" + std::to_string(i++), p, 10.0, 1.0});
  return f;
}

// Every point of every edge is equidistant from its two generators, and no generator is closer.
void expectVoronoiProperty(const ThreatField& f, const VoronoiRoadmap& map) {
  const double tol = 1e-7 * f.battlefield.diagonal();
  for (const RoadmapEdge& e : map.edges) {
    const Vec2 a = map.edgeStart(e), b = map.edgeEnd(e);
    EXPECT_GT((b - a).norm(), 0.0) << "zero-length edge";
    EXPECT_TRUE(f.battlefield.contains(a) && f.battlefield.contains(b));
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const Vec2 p = a + t * (b - a);
      const double da = (p - f.generatorPosition(e.generatorA)).norm();
      const double db = (p - f.generatorPosition(e.generatorB)).norm();
      EXPECT_NEAR(da, db, tol) << "edge " << e.a << "-" << e.b << " at t=" << t;
      for (size_t g = 0; g < f.threatCount(); ++g) {
        EXPECT_GE((p - f.threatPosition(g)).norm(), da - tol) << "generator " << g << " is closer";
      }
    }
  }
}

TEST(VoronoiRoadmap, PropertyOverRandomFields) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const ThreatField f = testing::randomField(seed, 3 + seed % 17, seed % 5);
    const VoronoiRoadmap map = VoronoiRoadmap::build(f);
    ASSERT_FALSE(map.edges.empty()) << "seed " << seed;
    expectVoronoiProperty(f, map);
  }
}

TEST(VoronoiRoadmap, EdgesAreUniqueAndNodesShared) {
  const ThreatField f = testing::randomField(7, 25, 5);
  const VoronoiRoadmap map = VoronoiRoadmap::build(f);
  std::set<std::pair<uint32_t, uint32_t>> seen;
  std::vector<int> degree(map.nodes.size(), 0);
  for (const RoadmapEdge& e : map.edges) {
    EXPECT_LT(e.a, e.b);
    EXPECT_TRUE(seen.insert({e.a, e.b}).second);
    ++degree[e.a];
    ++degree[e.b];
  }
  // Interior Voronoi vertices join three edges (no four cocircular random points): the graph
  // is connected through shared nodes, not a bag of loose segments.
  int interiorDegree3 = 0;
  for (size_t i = 0; i < map.nodes.size(); ++i) {
    const Vec2& p = map.nodes[i];
    const bool onBorder =
        p.x() <= 1e-6 || p.y() <= 1e-6 || p.x() >= 1000 - 1e-6 || p.y() >= 1000 - 1e-6;
    if (onBorder) {
      EXPECT_EQ(degree[i], 1);
    } else {
      EXPECT_EQ(degree[i], 3) << "node " << i;
      ++interiorDegree3;
    }
  }
  EXPECT_GT(interiorDegree3, 10);
}

TEST(VoronoiRoadmap, NoThreatsOrOneThreatGiveNoEdges) {
  EXPECT_TRUE(VoronoiRoadmap::build(radarsAt({})).edges.empty());
  EXPECT_TRUE(VoronoiRoadmap::build(radarsAt({{500, 500}})).edges.empty());
}

TEST(VoronoiRoadmap, TwoThreatsGiveTheirBisectorAcrossTheField) {
  const ThreatField f = radarsAt({{300, 500}, {700, 500}});
  const VoronoiRoadmap map = VoronoiRoadmap::build(f);
  ASSERT_EQ(map.edges.size(), 1u);
  const Vec2 a = map.edgeStart(map.edges[0]), b = map.edgeEnd(map.edges[0]);
  EXPECT_NEAR(a.x(), 500.0, 1e-9);
  EXPECT_NEAR(b.x(), 500.0, 1e-9);
  EXPECT_NEAR(std::abs(a.y() - b.y()), 1000.0, 1e-9);  // clipped to the whole field height
  expectVoronoiProperty(f, map);
}

TEST(VoronoiRoadmap, CollinearThreatsGiveParallelLines) {
  const ThreatField f = radarsAt({{100, 100}, {300, 300}, {500, 500}, {700, 700}});
  const VoronoiRoadmap map = VoronoiRoadmap::build(f);
  EXPECT_EQ(map.edges.size(), 3u);
  expectVoronoiProperty(f, map);
}

TEST(VoronoiRoadmap, DuplicateThreatsCollapse) {
  const ThreatField f = radarsAt({{300, 500}, {300, 500}, {700, 500}, {700, 500}});
  const VoronoiRoadmap map = VoronoiRoadmap::build(f);
  EXPECT_EQ(map.generatorCount, 2u);
  ASSERT_EQ(map.edges.size(), 1u);
  // The first of each duplicate pair is the generator.
  EXPECT_EQ(map.edges[0].generatorA, 0u);
  EXPECT_EQ(map.edges[0].generatorB, 2u);
}

TEST(VoronoiRoadmap, CocircularThreatsDropZeroLengthEdge) {
  // Four corners of a square share one circumcircle: the two Delaunay triangles have the same
  // circumcentre, so the dual of the diagonal has zero length and must be dropped.
  const ThreatField f = radarsAt({{400, 400}, {600, 400}, {600, 600}, {400, 600}});
  const VoronoiRoadmap map = VoronoiRoadmap::build(f);
  EXPECT_EQ(map.edges.size(), 4u);  // a cross from the centre to the four sides
  expectVoronoiProperty(f, map);
  int centreDegree = 0;
  for (const RoadmapEdge& e : map.edges) {
    if ((map.edgeStart(e) - Vec2(500, 500)).norm() < 1e-9) ++centreDegree;
    if ((map.edgeEnd(e) - Vec2(500, 500)).norm() < 1e-9) ++centreDegree;
  }
  EXPECT_EQ(centreDegree, 4);
}

// A triangle so flat (its third point 1e-320 km off the line of the other two, a subnormal)
// that its circumcentre's denominator underflows: the exact predicates still call it a
// triangle, and the rounded circumcentre is infinite. Its Voronoi vertex lies far off the field
// on the side the exact predicates say, so the roadmap is what the Voronoi diagram is: finite,
// on the field, equidistant; built and changed in place alike (fuzz_planner's
// regressions/planner/voronoi-updater-nan-cell, a NaN cell in the updater).
TEST(VoronoiRoadmap, ATriangleTooFlatForItsRoundedCircumcentreGivesTheDiagram) {
  // R0 and R1 on the line y = 0, R2 between them 1e-320 km above it, R3 above: the triangle
  // R0 R1 R2 is Delaunay (nothing below the line) and its Voronoi vertex lies ~1e323 km below.
  // The bisectors R0|R2 and R2|R1 run from above the line down to the field's bottom border.
  ThreatField f = radarsAt({{400, 0}, {600, 0}, {500, 1e-320}, {500, 300}});
  f.battlefield = Rect{{0, -500}, {1000, 500}};
  auto expectTheDiagram = [&](const VoronoiRoadmap& map, const ThreatField& field) {
    for (const Vec2& n : map.nodes) EXPECT_TRUE(std::isfinite(n.x()) && std::isfinite(n.y()));
    expectVoronoiProperty(field, map);
    auto reachesBottom = [&](uint32_t ga, uint32_t gb) {
      for (const RoadmapEdge& e : map.edges)
        if (std::min(e.generatorA, e.generatorB) == ga &&
            std::max(e.generatorA, e.generatorB) == gb &&
            std::min(map.edgeStart(e).y(), map.edgeEnd(e).y()) == -500.0)
          return true;
      return false;
    };
    EXPECT_TRUE(reachesBottom(0, 2)) << "the bisector of R0 and R2";
    EXPECT_TRUE(reachesBottom(1, 2)) << "the bisector of R1 and R2";
  };
  expectTheDiagram(VoronoiRoadmap::build(f), f);

  // The flat point popping up in place: the same diagram.
  ThreatField before = f;
  before.radars.erase(before.radars.begin() + 2);
  VoronoiUpdater updater(before);
  VoronoiUpdater::EdgeChanges changes;
  ThreatField after = before;
  after.radars.push_back(f.radars[2]);
  ASSERT_TRUE(updater.insert(after, static_cast<uint32_t>(after.radars.size() - 1), changes));
  expectVoronoiProperty(after, updater.roadmap());
  for (const Vec2& n : updater.roadmap().nodes)
    EXPECT_TRUE(std::isfinite(n.x()) && std::isfinite(n.y()));
  EXPECT_EQ(updater.roadmap().edges.size(), VoronoiRoadmap::build(after).edges.size());
}

TEST(VoronoiRoadmap, SameFieldSameGraph) {
  const ThreatField f = testing::randomField(11, 30, 6);
  const VoronoiRoadmap a = VoronoiRoadmap::build(f), b = VoronoiRoadmap::build(f);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
  for (size_t i = 0; i < a.edges.size(); ++i) {
    EXPECT_EQ(a.edges[i].a, b.edges[i].a);
    EXPECT_EQ(a.edges[i].b, b.edges[i].b);
  }
}

}  // namespace
}  // namespace uav::planner
