#include "planner/plan.h"

#include <algorithm>
#include <cmath>

namespace uav::planner {

std::string_view toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Found:
      return "found";
    case PlanStatus::NoSafePath:
      return "no_safe_path";
    case PlanStatus::StartInKillZone:
      return "start_in_kill_zone";
    case PlanStatus::GoalInKillZone:
      return "goal_in_kill_zone";
  }
  return "unknown";
}

double clearMargin(const ThreatField& field, const Polyline& path) {
  if (path.size() < 2) return field.radarMargin(path.empty() ? Vec2(0, 0) : path.front());
  const double tol = 1e-9 * std::max(1.0, field.battlefield.diagonal());
  const size_t last = path.size() - 2;
  double margin = INFINITY;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], b = path[i + 1];
    for (const Radar& r : field.radars) {
      // An end on the circle, left (or reached) along a direction away from the radar: the
      // segment is nearest the radar at that end, exactly on the circle, and clear elsewhere.
      const bool startOn = i == 0 && std::abs((a - r.position).norm() - r.killRadius) <= tol &&
                           (b - a).dot(a - r.position) > 0.0;
      const bool goalOn = i == last && std::abs((b - r.position).norm() - r.killRadius) <= tol &&
                          (a - b).dot(b - r.position) > 0.0;
      if (startOn || goalOn) continue;
      margin = std::min(margin, distancePointSegment(a, b, r.position) - r.killRadius);
    }
  }
  return margin;
}

void finishPlan(const ThreatField& field, Plan& plan) {
  plan.cost = CostParts{};
  plan.path.clear();
  for (const PlanPart& part : plan.parts) {
    plan.cost += part.cost;
    for (const Vec2& p : part.points)
      if (plan.path.empty() || plan.path.back() != p) plan.path.push_back(p);
  }
  plan.total = plan.cost.weighted(plan.k);
  plan.minRadarMargin = clearMargin(field, plan.path);
  plan.status = plan.minRadarMargin > 0.0 ? PlanStatus::Found : PlanStatus::NoSafePath;
  if (!plan.found()) plan.reason = "internal: the joined path touches a kill zone";
}

std::string_view toString(PlanPart::Kind k) {
  switch (k) {
    case PlanPart::Kind::StartConnector:
      return "start_connector";
    case PlanPart::Kind::Route:
      return "route";
    case PlanPart::Kind::GoalConnector:
      return "goal_connector";
    case PlanPart::Kind::Direct:
      return "direct";
    case PlanPart::Kind::Path:
      return "path";
  }
  return "unknown";
}

}  // namespace uav::planner
