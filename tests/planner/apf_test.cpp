#include "planner/methods/paper/apf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace uav::planner {
namespace {

ThreatField fieldWith(std::vector<Radar> radars) {
  ThreatField f;
  f.battlefield = Rect{{0, 0}, {1000, 1000}};
  f.radars = std::move(radars);
  return f;
}

// Largest heading change between consecutive steps, measured on the path itself.
double measuredMaxTurn(const Polyline& path) {
  double worst = 0.0;
  for (size_t i = 2; i < path.size(); ++i) {
    const Vec2 a = path[i - 1] - path[i - 2], b = path[i] - path[i - 1];
    worst =
        std::max(worst, std::abs(wrapAngle(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()))));
  }
  return worst;
}

TEST(Apf, ReachesGoalInOpenField) {
  const ThreatField f = fieldWith({});
  const ApfParams p;
  const ApfResult r = runApf(f, p, {100, 100}, {700, 500}, NAN);
  ASSERT_EQ(r.status, ApfStatus::Reached);
  EXPECT_EQ(r.path.back(), Vec2(700, 500));
  // A straight line in open field: length within one step of the distance.
  EXPECT_LT(polylineLength(r.path), (Vec2(700, 500) - Vec2(100, 100)).norm() + p.step);
  for (size_t i = 1; i + 1 < r.path.size(); ++i)
    EXPECT_NEAR((r.path[i] - r.path[i - 1]).norm(), p.step, 1e-9);
}

TEST(Apf, RespectsTurnLimitOnEveryStep) {
  // Start heading away from the goal, with radars on the way: the walk must turn around
  // through several steps, never more than the limit at once.
  const ThreatField f = fieldWith({{"A", {400, 420}, 40, 1}, {"B", {600, 560}, 50, 1}});
  ApfParams p;
  p.maxTurn = 30.0 * std::numbers::pi / 180.0;
  const ApfResult r =
      runApf(f, p, {200, 300}, {800, 700}, std::numbers::pi);  // heading -x, goal at +x
  ASSERT_EQ(r.status, ApfStatus::Reached);
  EXPECT_LE(measuredMaxTurn(r.path), p.maxTurn + 1e-9);
  EXPECT_LE(r.maxTurn, p.maxTurn + 1e-12);
  // The first step follows the initial heading within the limit.
  const Vec2 first = r.path[1] - r.path[0];
  EXPECT_LE(std::abs(wrapAngle(std::atan2(first.y(), first.x()) - std::numbers::pi)),
            p.maxTurn + 1e-9);
}

TEST(Apf, NeverEntersAKillZone) {
  // A radar straddling the straight line from start to goal.
  const ThreatField f = fieldWith({{"A", {500, 500}, 80, 1}});
  const ApfResult r = runApf(f, ApfParams{}, {150, 480}, {850, 520}, NAN);
  ASSERT_EQ(r.status, ApfStatus::Reached);
  EXPECT_GT(f.radarMargin(r.path), 0.0);
}

TEST(Apf, StopsAtTheStepThatWouldEnterAKillZone) {
  // Repulsion too weak to turn the walk: it flies straight at the circle and must stop at the
  // step that would cross it, outside. (Steps far from every circle skip the check: the one
  // nearest must not.) Alone, and among 40 radars, where the threat index's grids answer.
  for (int others : {0, 40}) {
    std::vector<Radar> radars{{"A", {500, 500}, 80, 1}};
    for (int i = 0; i < others; ++i)
      radars.push_back({"F" + std::to_string(i), {20.0 + 24.0 * i, 980}, 5, 1});
    const ThreatField f = fieldWith(radars);
    ApfParams p;
    p.eta = 1e-30;
    const ApfResult r = runApf(f, p, {150, 500.5}, {850, 499.5}, NAN);
    ASSERT_EQ(r.status, ApfStatus::EnteredKillZone) << toString(r.status);
    EXPECT_GT(f.radarMargin(r.path), 0.0);
    EXPECT_LE(f.radarMargin(r.path.back()), p.step) << "stopped within a step of the circle";
  }
}

TEST(Apf, GoalNextToAThreatIsReachableThanksToRhoGFactor) {
  // The goal lies 10 km outside a kill zone, deep inside the repulsion range. The rho_g^n
  // factor makes the repulsion vanish at the goal, so the walk arrives.
  const ThreatField f = fieldWith({{"A", {500, 500}, 60, 1}});
  ApfParams p;
  const Vec2 goal{570, 500};
  const ApfResult r = runApf(f, p, {900, 520}, goal, NAN);
  ASSERT_EQ(r.status, ApfStatus::Reached) << toString(r.status);
  EXPECT_EQ(r.path.back(), goal);
}

TEST(Apf, ReportsLocalMinimumInATrap) {
  // A cup of overlapping kill zones open towards the start, the goal behind its bottom:
  // attraction pulls into the cup, repulsion holds the walk there. It must say so, not loop.
  std::vector<Radar> cup;
  for (int i = -4; i <= 4; ++i) {
    const double a = i * 0.3;  // arc around (500, 500) facing -x
    cup.push_back(
        {"C" + std::to_string(i), {500 + 100 * std::cos(a), 500 + 100 * std::sin(a)}, 30, 1});
  }
  const ThreatField f = fieldWith(cup);
  const ApfResult r = runApf(f, ApfParams{}, {200, 500}, {800, 500}, NAN);
  EXPECT_EQ(r.status, ApfStatus::LocalMinimum) << toString(r.status);
  EXPECT_GT(f.radarMargin(r.path), 0.0);
  EXPECT_NE(r.path.back(), Vec2(800, 500));
}

TEST(Apf, StepLimitIsAStatusNotAHang) {
  ApfParams p;
  p.maxSteps = 10;
  const ApfResult r = runApf(fieldWith({}), p, {0, 0}, {900, 900}, NAN);
  EXPECT_EQ(r.status, ApfStatus::StepLimit);
  EXPECT_EQ(r.path.size(), 11u);
}

}  // namespace
}  // namespace uav::planner
