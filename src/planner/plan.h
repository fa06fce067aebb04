#pragma once
/// What the planner returns: a status, the flown polyline and its cost, part by part.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/cost/edge_cost.h"
#include "planner/geometry.h"
#include "planner/method.h"
#include "planner/methods/paper/apf.h"

namespace uav::planner {

enum class PlanStatus {
  Found,            ///< a plan that keeps outside every kill zone
  NoSafePath,       ///< every connector or route candidate crosses a kill zone or stalls
  StartInKillZone,  ///< the start lies inside a radar's kill zone
  GoalInKillZone,   ///< the goal lies inside a radar's kill zone
};

std::string_view toString(PlanStatus s);

/// One part of a plan: an APF connector, the Dijkstra route along Voronoi edges, a direct leg,
/// or the whole path of a method that does not cut it into parts.
struct PlanPart {
  enum class Kind { StartConnector, Route, GoalConnector, Direct, Path };
  Kind kind = Kind::Route;
  Polyline points;  ///< km; consecutive parts share their joint point
  CostParts cost;   ///< as the method costs it
  /// The yardstick of every method: pieces of at most 1 km (fine_cost.h); set by addFineCost.
  std::optional<CostParts> costFine;
};

std::string_view toString(PlanPart::Kind k);

/// What a plan is asked for: Planner::plan's one argument.
struct PlanRequest {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  /// The UAV's heading at the start (rad), which the first connector must respect; NaN: free.
  double headingRad = NAN;
  /// Also measure the found plan with the yardstick every method is judged by (costFine of the
  /// plan and its parts, fine_cost.h), outside the plan's planningMs.
  bool yardstick = false;
};

struct Plan {
  Method method = Method::Paper;  ///< which method made it
  PlanStatus status = PlanStatus::NoSafePath;
  std::string reason;  ///< why, when not Found: for the user, not for parsing
  /// Empty, or which completeness fallback made the plan when the method's own way found none
  /// ("completed_roadmap", "corridor_graph"; docs/planner.md); `reason` then says why.
  std::string fallback;
  double k = 0.5;                     ///< the weight the plan was made with
  std::vector<PlanPart> parts;        ///< in flight order
  Polyline path;                      ///< all parts joined, from the start to the goal, km
  CostParts cost;                     ///< sum over the parts
  std::optional<CostParts> costFine;  ///< sum of the parts' fine costs; set by addFineCost
  double total = 0.0;                 ///< J of equation (5): cost.weighted(k)
  std::vector<uint32_t> routeNodes;   ///< roadmap nodes along the route
  std::vector<uint32_t> routeEdges;   ///< roadmap edges along the route
  bool startInsideThreatRegion = false;
  bool goalInsideThreatRegion = false;
  double minRadarMargin = INFINITY;  ///< clearMargin of the path, km
  /// Wall time the method took, ms (Planner::plan measures it; the yardstick is left out).
  double planningMs = 0.0;

  bool found() const { return status == PlanStatus::Found; }
  double length() const { return cost.fuel; }
};

/// Smallest (distance to a radar - r0) along the path, km, not counting a start or goal that lies
/// on a kill circle (within 1e-9 of the field's diagonal) when the path leaves or reaches it
/// from outside: planning from and to such points is allowed.
/// With `index` (of `field`) only the radars near each segment are visited: the same number.
double clearMargin(const ThreatField& field, const Polyline& path,
                   const ThreatIndex* index = nullptr);

/// For a point on a kill circle (within `clearance` of it, outside): the radial step out of it,
/// {p, p moved out along the radius to 2 x clearance from the circle}, when that step is clear
/// of every other kill zone. Empty when p is well clear of every circle (or inside one).
Polyline leaveKillCircle(const ThreatField& field, const Vec2& p, double clearance);

/// The statuses every method shares before it searches: when the start or the goal lies inside a
/// kill zone (more than 1e-9 of the field's diagonal: a point on a circle is planned from and
/// to), sets plan's status and reason and returns true.
bool endsInKillZone(const ThreatField& field, const Vec2& start, const Vec2& goal, Plan& plan);

/// Completes a plan whose parts are set: joins them into `path` (shared joints once), sums
/// `cost`, sets `total` = cost.weighted(plan.k) and `minRadarMargin`, and the status: Found when
/// the path keeps outside every kill zone and inside the battlefield, else NoSafePath with the
/// reason.
void finishPlan(const ThreatField& field, Plan& plan, const ThreatIndex* index = nullptr);

}  // namespace uav::planner
