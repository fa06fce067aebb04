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

Polyline leaveKillCircle(const ThreatField& field, const Vec2& p, double clearance) {
  double best = INFINITY;
  const Radar* nearest = nullptr;
  for (const Radar& r : field.radars) {
    const double m = killMargin((p - r.position).norm(), r.killRadius);
    if (m < best) {
      best = m;
      nearest = &r;
    }
  }
  const double tol = field.battlefield.tolerance();
  if (nearest == nullptr || best >= 2.0 * clearance || best < -tol) return {};
  const Vec2 away = p - nearest->position;
  const double d = away.norm();
  if (d <= 0.0) return {};
  const Vec2 out = nearest->position + (nearest->killRadius + 2.0 * clearance) * (away / d);
  // The radial step touches the circle only at p itself; the rest must be clear of every disc.
  for (const Radar& r : field.radars) {
    if (&r == nearest) continue;
    if (killMargin((p - r.position).norm(), r.killRadius) <= 0.0) return {};
    if (killMargin(distancePointSegment(p, out, r.position), r.killRadius) <= 0.0) return {};
  }
  return {p, out};
}

bool endsInKillZone(const ThreatField& f, const Vec2& start, const Vec2& goal, Plan& plan) {
  const double tol = f.battlefield.tolerance();
  if (f.radarMargin(start) < -tol) {
    plan.status = PlanStatus::StartInKillZone;
    plan.reason = "the start lies inside a radar's kill zone";
    return true;
  }
  if (f.radarMargin(goal) < -tol) {
    plan.status = PlanStatus::GoalInKillZone;
    plan.reason = "the goal lies inside a radar's kill zone";
    return true;
  }
  return false;
}

void finishPlan(const ThreatField& field, Plan& plan, const ThreatIndex* index) {
  plan.cost = CostParts{};
  plan.path.clear();
  for (const PlanPart& part : plan.parts) {
    plan.cost += part.cost;
    for (const Vec2& p : part.points)
      if (plan.path.empty() || plan.path.back() != p) plan.path.push_back(p);
  }
  plan.total = plan.cost.weighted(plan.k);
  plan.minRadarMargin = clearMargin(field, plan.path, index);
  // The APF knows nothing of the battlefield's border: a walk may leave the field, and a plan
  // that does is no plan (the completeness fallbacks then find one inside).
  const Rect& r = field.battlefield;
  const double tol = r.tolerance();
  const bool inside = std::all_of(plan.path.begin(), plan.path.end(),
                                  [&](const Vec2& p) { return r.contains(p, tol); });
  plan.status = plan.minRadarMargin > 0.0 && inside ? PlanStatus::Found : PlanStatus::NoSafePath;
  if (!inside)
    plan.reason = "the path leaves the battlefield";
  else if (!plan.found())
    plan.reason = "internal: the joined path touches a kill zone";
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
