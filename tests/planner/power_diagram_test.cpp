#include "planner/corridor/power_diagram.h"

#include <gtest/gtest.h>

#include <random>

#include "random_field.h"

namespace uav::planner {
namespace {

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool insidePolygon(const Polyline& poly, const Vec2& p, double tol) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (cross(b - a, p - a) < -tol * (b - a).norm()) return false;
  }
  return true;
}

TEST(PowerDiagram, CellsAreConvexInsideTheFieldAndHoldTheirPoints) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const ThreatField f = testing::randomField(seed, 25, 6);
    const PowerDiagram d = PowerDiagram::build(f);
    ASSERT_FALSE(d.cells.empty());
    for (const PowerCell& c : d.cells) {
      ASSERT_GE(c.polygon.size(), 3u);
      ASSERT_EQ(c.polygon.size(), c.across.size());
      for (size_t i = 0; i < c.polygon.size(); ++i) {
        EXPECT_TRUE(
            f.battlefield.contains(c.polygon[i]) ||
            (c.polygon[i] - c.polygon[i].cwiseMax(f.battlefield.min).cwiseMin(f.battlefield.max))
                    .norm() < 1e-9);
        const Vec2 a = c.polygon[i], b = c.polygon[(i + 1) % c.polygon.size()],
                   e = c.polygon[(i + 2) % c.polygon.size()];
        EXPECT_GE(cross(b - a, e - b), -1e-6) << "cell " << c.generator << " is not convex";
      }
    }
    // Random points: the located cell holds the point, and the key property holds: a point of
    // cell i inside any kill disc lies in disc i.
    std::mt19937_64 rng(seed);
    for (int n = 0; n < 2000; ++n) {
      const Vec2 p(1000.0 * (rng() >> 11) / 9007199254740992.0,
                   1000.0 * (rng() >> 11) / 9007199254740992.0);
      const int32_t c = d.locate(p);
      ASSERT_GE(c, 0);
      EXPECT_TRUE(insidePolygon(d.cells[c].polygon, p, 1e-6));
      const PowerGenerator& own = d.generators[d.cells[c].generator];
      for (const Radar& r : f.radars) {
        if ((p - r.position).norm() < r.killRadius) {
          EXPECT_LT(own.power(p), 0.0) << "point in a kill disc but not in its cell's own disc";
        }
      }
    }
  }
}

TEST(PowerDiagram, AHiddenDiscHasNoCellAndAnEmptyFieldOneFreeCell) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {100, 100}};
  f.radars = {{"big", {50, 50}, 30, 1}, {"inside", {55, 50}, 5, 1}};
  const PowerDiagram d = PowerDiagram::build(f);
  EXPECT_GE(d.cellOf[0], 0);
  EXPECT_EQ(d.cellOf[1], -1) << "a disc inside another has an empty power cell";

  ThreatField empty;
  empty.battlefield = Rect{{0, 0}, {10, 20}};
  const PowerDiagram e = PowerDiagram::build(empty);
  ASSERT_EQ(e.cells.size(), 1u);
  EXPECT_EQ(e.generators[0].radar, -1);
  EXPECT_EQ(e.locate({5, 5}), 0);
  EXPECT_EQ(e.locate({50, 5}), -1) << "outside the battlefield";
}

TEST(PowerDiagram, CollinearAndDuplicateThreatsStillPartitionTheField) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {300, 100}};
  for (int i = 0; i < 5; ++i)
    f.radars.push_back({"R" + std::to_string(i), {50.0 + 50 * i, 50}, 10, 1});
  f.radars.push_back({"dup", {100, 50}, 10, 1});
  const PowerDiagram d = PowerDiagram::build(f);
  EXPECT_EQ(d.cells.size(), 5u) << "the duplicate keeps no cell of its own";
  double area = 0.0;
  for (const PowerCell& c : d.cells)
    for (size_t i = 0; i < c.polygon.size(); ++i)
      area += 0.5 * cross(c.polygon[i], c.polygon[(i + 1) % c.polygon.size()]);
  EXPECT_NEAR(area, 300.0 * 100.0, 1e-6) << "the cells tile the battlefield";
}

}  // namespace
}  // namespace uav::planner
