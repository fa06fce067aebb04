#include "team/holding.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "planner/fine_cost.h"
#include "planner/planner.h"
#include "planner/threat_index.h"

namespace uav::team {
namespace {

using planner::Polyline;
using planner::Vec2;

/// A circle of radius r entered at p heading h, on `side`, as 72 chords.
Polyline circleAt(const Vec2& p, double h, double r, int side, Vec2& centre) {
  const Vec2 normal(-std::sin(h), std::cos(h));
  centre = p + side * r * normal;
  Polyline out;
  const double start = std::atan2(p.y() - centre.y(), p.x() - centre.x());
  constexpr int kChords = 72;
  for (int i = 0; i <= kChords; ++i) {
    const double a = start + side * 2.0 * std::numbers::pi * i / kChords;
    out.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  out.front() = p;  // on the path and closed, exactly
  out.back() = p;
  return out;
}

}  // namespace

std::optional<HoldingPlace> cheapestHoldingPlace(
    const planner::Planner& planner, const Polyline& path, double radiusKm, double stepKm,
    const std::function<bool(const planner::Vec2& centre)>& acceptable) {
  std::optional<HoldingPlace> best;
  if (path.size() < 2 || !(radiusKm > 0.0) || !(stepKm > 0.0)) return best;
  // The places: every stepKm of arc length from the path's start, and its end.
  struct Place {
    Vec2 point;
    double heading, along;
  };
  std::vector<Place> places;
  double walked = 0.0, lastHeading = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], b = path[i + 1];
    const double length = (b - a).norm();
    if (length <= 0.0) continue;
    lastHeading = std::atan2(b.y() - a.y(), b.x() - a.x());
    for (double s = std::ceil(walked / stepKm) * stepKm - walked; s < length; s += stepKm)
      places.push_back({a + s / length * (b - a), lastHeading, walked + s});
    walked += length;
  }
  places.push_back({path.back(), lastHeading, walked});

  const double k = planner.params().k;
  for (const Place& at : places) {
    for (int side : {1, -1}) {
      HoldingPlace place;
      place.alongKm = at.along;
      place.side = side;
      place.circle = circleAt(at.point, at.heading, radiusKm, side, place.centre);
      if (acceptable && !acceptable(place.centre)) continue;
      if (!planner::flyable(planner.field().battlefield, planner.threatIndex(), place.circle))
        continue;
      place.cost = planner::fineCost(planner.costModel(), place.circle, planner.costPieceLength())
                       .weighted(k);
      if (!best || place.cost < best->cost) best = std::move(place);  // ties: the earliest
    }
  }
  return best;
}

}  // namespace uav::team
