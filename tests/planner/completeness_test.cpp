// Completeness, for both methods: whenever a safe path exists inside the battlefield, one is
// found; no_safe_path only when there is none, with a reason that names what blocks. The
// cases below are the ones docs/errors.md lists under "Awkward inputs".
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>

#include "free_space_grid.h"
#include "planner/methods/paper/paper_method.h"
#include "planner/planner.h"
#include "random_field.h"
#include "sanitized.h"

namespace uav::planner {
namespace {

Plan planWith(Method m, const ThreatField& f, const Vec2& s, const Vec2& g, double k = 0.5) {
  PlannerParams p;
  p.method = m;
  p.k = k;
  return Planner(f, p).plan({s, g});
}

void expectSafe(const ThreatField& f, const Plan& plan, const Vec2& s, const Vec2& g,
                const std::string& what) {
  ASSERT_TRUE(plan.found()) << what << ": " << plan.reason;
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_EQ(plan.path.front(), s) << what;
  EXPECT_EQ(plan.path.back(), g) << what;
  EXPECT_GT(clearMargin(f, plan.path), 0.0) << what;
  for (const Vec2& p : plan.path) EXPECT_TRUE(f.battlefield.contains(p)) << what;
}

// 200 seeded fields, from sparse (kill discs of 5 % of the field's area in all) to past the
// percolation of the discs (160 %: they overlap into walls and enclose many points): wherever the
// comparison's 5 km grid finds a safe way, both methods find one; where neither finds one the
// corridor graph says what encloses the point.
TEST(Completeness, BothMethodsFindAWayWheneverTheFiveKmGridDoes) {
  const double size = 4000.0;
  int grid = 0, enclosed = 0, paperFallbacks = 0;
  // A sanitized build takes every 11th field (11 is prime to the 10 radar counts and the 20
  // coverages, so all of both still come up) and checks each, not the counts below.
  const int stride = kSanitizedBuild ? 11 : 1;
  for (int i = 0; i < 200; i += stride) {
    const int radars = 10 + (i % 10) * 25;
    const double coverage = 0.05 + 1.55 * ((i / 10) % 20) / 19.0;  // sum of disc areas / field
    const double r = std::sqrt(coverage * size * size / (radars * std::numbers::pi));
    ThreatField f = testing::randomField(1000 + i, radars, radars / 8, size, 0.6 * r, 1.4 * r);
    for (Radar& rd : f.radars) rd.gain = 1e10 * std::pow(rd.killRadius / 120.0, 4);
    std::mt19937_64 rng(i);
    const Vec2 s = testing::randomFreePoint(f, rng), g = testing::randomFreePoint(f, rng);
    const bool gridFinds = testing::gridConnects(f, s, g, 5.0);
    const Plan paper = planWith(Method::Paper, f, s, g);
    const Plan refined = planWith(Method::Refined, f, s, g);
    const std::string what = "field " + std::to_string(i);
    if (gridFinds) {
      ++grid;
      expectSafe(f, paper, s, g, what + " (paper)");
      expectSafe(f, refined, s, g, what + " (refined)");
    }
    if (paper.found()) expectSafe(f, paper, s, g, what + " (paper)");
    if (refined.found()) expectSafe(f, refined, s, g, what + " (refined)");
    // Both end in the same complete graph: they agree on whether a way exists.
    EXPECT_EQ(paper.found(), refined.found()) << what;
    if (!paper.fallback.empty()) ++paperFallbacks;
    if (!refined.found()) {
      ++enclosed;
      EXPECT_EQ(refined.status, PlanStatus::NoSafePath);
      EXPECT_NE(refined.reason.find("is enclosed by the kill zones of"), std::string::npos)
          << what << ": " << refined.reason;
      EXPECT_EQ(paper.reason, refined.reason) << what;
    }
  }
  std::printf("%d of 200 joined by the grid, %d enclosed, %d paper plans by a fallback\n", grid,
              enclosed, paperFallbacks);
  if (kSanitizedBuild) return;
  EXPECT_GE(grid, 100);
  EXPECT_GE(enclosed, 30) << "dense fields enclose many points";
  EXPECT_GE(paperFallbacks, 1) << "the paper's own pipeline fails somewhere and is completed";
}

// Three radars in a column whose kill zones overlap: the only ways run along the battlefield's
// top and bottom border, where the Voronoi roadmap has no edge and the APF leg stalls.
TEST(Completeness, APassageAlongTheBorderIsFoundByBothMethods) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  f.radars = {{"R1", {2000, 1000}, 720, 1e10},
              {"R2", {2000, 2000}, 720, 1e10},
              {"R3", {2000, 3000}, 720, 1e10}};
  const Vec2 s{400, 2000}, g{3600, 2000};
  const Plan pipeline = [&] {
    const Planner planner(f, PlannerParams{});
    return planPaperPipeline(planner, s, g, NAN);
  }();
  EXPECT_FALSE(pipeline.found()) << "the paper's own pipeline finds no way here";
  for (Method m : {Method::Paper, Method::Refined}) {
    const Plan plan = planWith(m, f, s, g);
    expectSafe(f, plan, s, g, std::string(toString(m)));
    double top = 0.0;
    for (const Vec2& p : plan.path) top = std::max(top, std::abs(p.y() - 2000.0));
    EXPECT_GT(top, 1700.0) << "the way runs past the column's end, near the border";
  }
}

TEST(Completeness, AStartOrTargetExactlyOnAKillCircleIsPlannedFromAndTo) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  f.radars = {{"R1", {1500, 1500}, 200, 1e10}, {"R2", {2600, 2700}, 150, 1e10}};
  const Vec2 onR1 = Vec2(1500, 1500) + 200.0 * Vec2(-0.6, -0.8);
  const Vec2 onR2 = Vec2(2600, 2700) + 150.0 * Vec2(0.0, 1.0);
  for (Method m : {Method::Paper, Method::Refined}) {
    expectSafe(f, planWith(m, f, onR1, {3500, 3500}), onR1, {3500, 3500}, "start on R1");
    expectSafe(f, planWith(m, f, {200, 200}, onR2), {200, 200}, onR2, "target on R2");
    expectSafe(f, planWith(m, f, onR1, onR2), onR1, onR2, "both on circles");
  }
}

// Fields 1 km and 2,000,000 km across, their threats scaled with them (the paper's 1 km APF step
// does not fit the first; its step bound runs out in the second).
TEST(Completeness, FieldsFromOneKmToTwoMillionKmAcross) {
  for (double size : {1.0, 2.0e6}) {
    const double scale = size / 4000.0;
    ThreatField f = testing::randomField(7, 14, 3, size, 80.0 * scale, 200.0 * scale);
    for (Radar& r : f.radars) r.gain = 1e10 * std::pow(scale, 4);
    for (SamSite& m : f.sams) m.range *= scale / 4.0;
    const Vec2 s = Vec2(0.02, 0.03) * size, g = Vec2(0.97, 0.96) * size;
    ASSERT_GT(f.radarMargin(s), 0.0);
    ASSERT_GT(f.radarMargin(g), 0.0);
    for (Method m : {Method::Paper, Method::Refined})
      expectSafe(f, planWith(m, f, s, g), s, g,
                 std::to_string(size) + " km, " + std::string(toString(m)));
  }
}

TEST(Completeness, NoSafePathOnlyWhenThereIsNoneAndTheReasonSaysWhatBlocks) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  for (int i = 0; i < 8; ++i) {
    const double a = i * std::numbers::pi / 4;
    f.radars.push_back({"R" + std::to_string(i + 1),
                        Vec2(2500, 2500) + 600.0 * Vec2(std::cos(a), std::sin(a)), 300.0, 1e10});
  }
  ASSERT_FALSE(testing::gridConnects(f, {300, 300}, {2500, 2500}, 5.0));
  for (Method m : {Method::Paper, Method::Refined}) {
    const Plan plan = planWith(m, f, {300, 300}, {2500, 2500});
    EXPECT_EQ(plan.status, PlanStatus::NoSafePath) << toString(m);
    EXPECT_NE(plan.reason.find(
                  "the goal is enclosed by the kill zones of R1, R2, R3, R4, R5, R6, R7, R8"),
              std::string::npos)
        << plan.reason;
  }
}

// A wall of kill zones across the field with one gap of 300 m: the only way through. Both
// methods find it (it is narrower than the grid baseline's cells), and keep out of both discs.
TEST(Completeness, APassageOfThreeHundredMetresIsFound) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  const double r = 110.0, step = 200.0;  // discs overlap by 20 km along the wall
  for (double x = -50.0; x <= 4050.0; x += step) {
    if (x > 1900.0 && x < 2100.0) continue;
    f.radars.push_back({"W" + std::to_string(f.radars.size()), Vec2(x, 2000.0), r, 1e10});
  }
  // The gap: two discs whose kill circles are 0.3 km apart on the wall's line.
  const double half = 0.15;
  f.radars.push_back({"GL", Vec2(2000.0 - half - r, 2000.0), r, 1e10});
  f.radars.push_back({"GR", Vec2(2000.0 + half + r, 2000.0), r, 1e10});
  const Vec2 s(1000.0, 500.0), g(3000.0, 3500.0);
  for (Method m : {Method::Paper, Method::Refined}) {
    const Plan plan = planWith(m, f, s, g);
    expectSafe(f, plan, s, g, std::string(toString(m)));
    EXPECT_LT(plan.minRadarMargin, half + 1e-9) << toString(m) << ": through the gap";
  }
}

// A start walled in by kill zones: no way out, and the reason says which enclose it.
TEST(Completeness, AnEnclosedStartHasNoSafePathAndTheReasonNamesTheWall) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {4000, 4000}};
  for (int i = 0; i < 8; ++i) {
    const double a = i * std::numbers::pi / 4;
    f.radars.push_back({"E" + std::to_string(i + 1),
                        Vec2(1000, 1000) + 600.0 * Vec2(std::cos(a), std::sin(a)), 300.0, 1e10});
  }
  for (Method m : {Method::Paper, Method::Refined}) {
    const Plan plan = planWith(m, f, {1000, 1000}, {3500, 3500});
    EXPECT_EQ(plan.status, PlanStatus::NoSafePath) << toString(m);
    EXPECT_NE(plan.reason.find("the start is enclosed by the kill zones of E1"), std::string::npos)
        << plan.reason;
  }
}

// The smallest fields: none, one, two and collinear threats (no Voronoi vertex at all, so the
// roadmap is a few parallel lines or empty). Both methods fly around the kill zones.
TEST(Completeness, NoneOneTwoAndCollinearThreatsArePlannedByBothMethods) {
  const Vec2 s(100.0, 500.0), g(900.0, 500.0);
  std::vector<std::pair<std::string, std::vector<Radar>>> cases = {
      {"no threats", {}},
      {"one", {{"A", {500, 500}, 80, 1e9}}},
      {"two", {{"A", {500, 420}, 60, 1e9}, {"B", {500, 580}, 60, 1e9}}},
      {"collinear", {}},
  };
  for (int i = 0; i < 5; ++i)
    cases[3].second.push_back({"C" + std::to_string(i), {300.0 + 100.0 * i, 500.0}, 40, 1e9});
  for (const auto& [name, radars] : cases) {
    ThreatField f;
    f.battlefield = Rect{{0, 0}, {1000, 1000}};
    f.radars = radars;
    for (Method m : {Method::Paper, Method::Refined})
      expectSafe(f, planWith(m, f, s, g), s, g, name + " (" + std::string(toString(m)) + ")");
  }
}

// Two radars a hair apart (down to 1e-12 km: CGAL sees them distinct, every ratio of their
// bisector is ill-conditioned) inside a field of others: the plans are still safe and finite.
TEST(Completeness, NearlyCoincidentThreatsArePlannedByBothMethods) {
  const Vec2 s(50.0, 50.0), g(950.0, 950.0);
  for (double gap : {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 1.0}) {
    ThreatField f;
    f.battlefield = Rect{{0, 0}, {1000, 1000}};
    f.radars = {{"A", {500, 500}, 100, 1e9},
                {"B", {500 + gap, 500}, 100, 1e9},
                {"C", {250, 700}, 60, 1e9},
                {"D", {700, 250}, 60, 1e9},
                {"E", {800, 800}, 50, 1e9}};
    for (Method m : {Method::Paper, Method::Refined}) {
      const std::string what = "gap " + std::to_string(gap) + " (" + std::string(toString(m)) + ")";
      const Plan plan = planWith(m, f, s, g);
      expectSafe(f, plan, s, g, what);
      EXPECT_TRUE(std::isfinite(plan.total)) << what;
    }
  }
}

// A regular grid of radars: every Voronoi vertex has four co-circular generators (CGAL's
// degenerate case). The way runs along the grid lines between the kill discs.
TEST(Completeness, ACoCircularGridIsPlannedByBothMethods) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      f.radars.push_back(
          {"G" + std::to_string(8 * i + j), {62.5 + 125.0 * i, 62.5 + 125.0 * j}, 45.0, 1e9});
  const Vec2 s(125.0, 0.0), g(875.0, 1000.0);
  for (Method m : {Method::Paper, Method::Refined}) {
    const Plan plan = planWith(m, f, s, g);
    expectSafe(f, plan, s, g, std::string(toString(m)));
    EXPECT_TRUE(std::isfinite(plan.total)) << toString(m);
  }
}

}  // namespace
}  // namespace uav::planner
