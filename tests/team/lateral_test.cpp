// The shapes of separation by a change of way (team/lateral.h): a step aside of a plan and the
// places to move aside to.
#include "team/lateral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "team/path_along.h"

namespace uav::team {
namespace {

using planner::Polyline;
using planner::Vec2;

double distanceToPath(const Polyline& path, const Vec2& p) {
  double d = INFINITY;
  for (size_t i = 1; i < path.size(); ++i)
    d = std::min(d, planner::distancePointSegment(path[i - 1], path[i], p));
  return d;
}

TEST(Sidestep, PassesThePointAsideOnTheSideAskedAndRejoinsThePath) {
  const Polyline path{{0, 0}, {50, 0}, {50, 40}};
  for (int side : {1, -1}) {
    const Polyline step = sidestepPath(path, {10, 0}, 10.0, 25.0, side, 3.0);
    EXPECT_EQ(step.front(), Vec2(10, 0));
    EXPECT_EQ(step.back(), path.back());
    // The vertex aside: 3 km left (+y) or right of the point 25 km along.
    bool aside = false;
    for (const Vec2& p : step) aside = aside || (p - Vec2(25, 3.0 * side)).norm() < 1e-9;
    EXPECT_TRUE(aside) << side;
    // It leaves 6 km before and rejoins 6 km after; every other vertex is on the path.
    size_t off = 0;
    for (const Vec2& p : step) off += distanceToPath(path, p) > 1e-9;
    EXPECT_EQ(off, 1u);
    EXPECT_NEAR(planner::polylineLength(step), 9.0 + 2.0 * std::hypot(6.0, 3.0) + 19.0 + 40.0,
                1e-9);
  }
}

TEST(Sidestep, NearTheEndKeepsTheEnd) {
  const Polyline path{{0, 0}, {20, 0}};
  const Polyline step = sidestepPath(path, {0, 0}, 0.0, 19.0, 1, 2.0);
  EXPECT_EQ(step.back(), Vec2(20, 0));
  EXPECT_NEAR((step[step.size() - 2] - Vec2(19, 2)).norm(), 0.0, 1e-9);
  // Where the UAV is already past where it would leave, it leaves from where it is.
  const Polyline late = sidestepPath(path, {18, 0.5}, 18.0, 19.0, -1, 2.0);
  EXPECT_EQ(late.front(), Vec2(18, 0.5));
  EXPECT_NEAR((late[1] - Vec2(19, -2)).norm(), 0.0, 1e-9);
}

TEST(AsidePlaces, NearestFirstAheadFirstThenRoundBothWays) {
  const double heading = std::numbers::pi / 2;  // north
  const std::vector<Vec2> places = asidePlaces({100, 100}, heading, {5.0, 10.0}, 8);
  ASSERT_EQ(places.size(), 16u);
  EXPECT_NEAR((places[0] - Vec2(100, 105)).norm(), 0.0, 1e-9);  // ahead
  EXPECT_LT(places[1].x(), 100.0);                              // then left of it (north-west)
  EXPECT_GT(places[2].x(), 100.0);                              // then right
  EXPECT_NEAR((places[7] - Vec2(100, 95)).norm(), 0.0, 1e-9);   // behind, last of the ring
  for (size_t i = 0; i < places.size(); ++i) {
    EXPECT_NEAR((places[i] - Vec2(100, 100)).norm(), i < 8 ? 5.0 : 10.0, 1e-9);
    for (size_t j = 0; j < i; ++j) EXPECT_GT((places[i] - places[j]).norm(), 1.0);
  }
}

TEST(PathAlong, PointsAndDirectionsByArcLength) {
  const Polyline path{{0, 0}, {3, 4}, {3, 10}};
  EXPECT_NEAR((pointAlong(path, 2.5) - Vec2(1.5, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pointAlong(path, 8.0) - Vec2(3, 7)).norm(), 0.0, 1e-12);
  EXPECT_EQ(pointAlong(path, 99.0), Vec2(3, 10));
  EXPECT_EQ(pointAlong(path, -1.0), Vec2(0, 0));
  EXPECT_NEAR((directionAlong(path, 1.0) - Vec2(0.6, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((directionAlong(path, 6.0) - Vec2(0, 1)).norm(), 0.0, 1e-12);
  const Polyline rest = remainingPath(path, 5.0);
  EXPECT_EQ(rest.front(), Vec2(3, 4));
  EXPECT_EQ(rest.back(), Vec2(3, 10));
}

}  // namespace
}  // namespace uav::team
