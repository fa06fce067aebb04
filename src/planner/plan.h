#pragma once
/// What the planner returns: a status, the flown polyline and its cost, part by part.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "planner/apf.h"
#include "planner/edge_cost.h"
#include "planner/geometry.h"

namespace uav::planner {

enum class PlanStatus {
  Found,            ///< a plan that keeps outside every kill zone
  NoSafePath,       ///< every connector or route candidate crosses a kill zone or stalls
  StartInKillZone,  ///< the start lies inside a radar's kill zone
  GoalInKillZone,   ///< the goal lies inside a radar's kill zone
};

std::string_view toString(PlanStatus s);

/// One part of a plan: an APF connector or the Dijkstra route along Voronoi edges.
struct PlanPart {
  enum class Kind { StartConnector, Route, GoalConnector, Direct };
  Kind kind = Kind::Route;
  Polyline points;  ///< km; consecutive parts share their joint point
  CostParts cost;
};

std::string_view toString(PlanPart::Kind k);

struct Plan {
  PlanStatus status = PlanStatus::NoSafePath;
  std::string reason;                ///< why, when not Found: for the user, not for parsing
  double k = 0.5;                    ///< the weight the plan was made with
  std::vector<PlanPart> parts;       ///< in flight order
  Polyline path;                     ///< all parts joined, from the start to the goal, km
  CostParts cost;                    ///< sum over the parts
  double total = 0.0;                ///< J of equation (5): cost.weighted(k)
  std::vector<uint32_t> routeNodes;  ///< roadmap nodes along the route
  std::vector<uint32_t> routeEdges;  ///< roadmap edges along the route
  bool startInsideThreatRegion = false;
  bool goalInsideThreatRegion = false;
  double minRadarMargin = INFINITY;  ///< smallest distance from the path to a radar minus r0, km

  bool found() const { return status == PlanStatus::Found; }
  double length() const { return cost.fuel; }
};

}  // namespace uav::planner
