#pragma once
/// Where an early UAV flies its holding circles (arrival.h): at the place of its path where a
/// circle of its turn radius, tangent to the path on either side, costs least by the paper's
/// rule and keeps outside every kill zone and inside the battlefield.
#include <functional>
#include <optional>

#include "planner/geometry.h"

namespace uav::planner {
class Planner;
}

namespace uav::team {

struct HoldingPlace {
  double alongKm = 0.0;  ///< where on the path the circle is entered, km from its start
  int side = 1;          ///< +1: the circle on the left of the path, -1: on the right
  planner::Vec2 centre = planner::Vec2::Zero();
  planner::Polyline circle;  ///< the circle flown, from the path point round to it
  double cost = 0.0;         ///< its J (the yardstick's moves, at the planner's k)
};

/// The cheapest place for one holding circle of `radiusKm` along `path`, tried every
/// `stepKm` (and at the path's end), or nullopt when no place is safe. With `acceptable`, only
/// circles whose centre it accepts (the team's: clear of the other UAVs' ways).
std::optional<HoldingPlace> cheapestHoldingPlace(
    const planner::Planner& planner, const planner::Polyline& path, double radiusKm,
    double stepKm = 10.0,
    const std::function<bool(const planner::Vec2& centre)>& acceptable = nullptr);

}  // namespace uav::team
