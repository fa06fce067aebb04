// Fuzz target: the planner. A threat field, a start, a goal, a method and a weight decoded from
// the bytes. Invariants: the call returns; the status is one of the four documented ones, and
// the right one when the start or the goal lies in a kill zone; a found path runs from the start
// to the goal inside the battlefield, never enters a kill zone, and has a finite cost.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "field_decoder.h"
#include "fuzz_check.h"
#include "planner/plan.h"
#include "planner/planner.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace uav::planner;
  uav::fuzz::ByteReader in(data, size);
  const ThreatField field = uav::fuzz::decodeField(in);
  const double extent = field.battlefield.width();
  const Vec2 start = uav::fuzz::decodePoint(in, extent);
  const Vec2 goal = uav::fuzz::decodePoint(in, extent);
  PlannerParams params;
  params.method = Method::all()[in.below(4)];  // the four built-ins: the corpus keeps its meaning
  params.k = in.unit();
  params.allowDirect = in.flag();
  params.rrtstar.iterations = 300;  // a budget, not logic: kept small
  params.grid.cellKm = extent / 48;
  uav::fuzz::scaleApfToField(params.apf, extent);
  const double heading = in.flag() ? NAN : in.in(-std::numbers::pi, std::numbers::pi);

  const Planner planner(field, params);
  const Plan plan = planner.plan({start, goal, heading});
  const std::string what = std::string(toString(params.method)) + ": " + plan.reason;

  const double tol = 1e-9 * std::max(1.0, field.battlefield.diagonal());
  switch (plan.status) {
    case PlanStatus::Found:
    case PlanStatus::NoSafePath:
    case PlanStatus::StartInKillZone:
    case PlanStatus::GoalInKillZone:
      break;
    default:
      FUZZ_CHECK(false, "an undocumented status %d", static_cast<int>(plan.status));
  }
  if (field.radarMargin(start) < -tol) {
    FUZZ_CHECK(plan.status == PlanStatus::StartInKillZone, "start in a zone: %s", what.c_str());
    return 0;
  }
  if (field.radarMargin(goal) < -tol) {
    FUZZ_CHECK(plan.status == PlanStatus::GoalInKillZone, "goal in a zone: %s", what.c_str());
    return 0;
  }
  if (!plan.found()) {
    FUZZ_CHECK(plan.status == PlanStatus::NoSafePath, "%s", what.c_str());
    FUZZ_CHECK(!plan.reason.empty(), "no safe path without a reason (%s)", what.c_str());
    return 0;
  }
  // A plan from a point to itself is that point; any other has both ends.
  FUZZ_CHECK(plan.path.size() >= 2 || (start == goal && plan.path.size() == 1),
             "a found path of %zu points", plan.path.size());
  FUZZ_CHECK(plan.path.front() == start && plan.path.back() == goal, "ends moved: %s",
             what.c_str());
  for (const Vec2& p : plan.path) {
    FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()), "a point not finite: %s",
               what.c_str());
    // Inside to rounding (1e-9 of the diagonal), as finishPlan defines it: a point on the
    // border may come out 1e-20 km beyond it.
    const Rect& r = field.battlefield;
    FUZZ_CHECK(p.x() >= r.min.x() - tol && p.x() <= r.max.x() + tol && p.y() >= r.min.y() - tol &&
                   p.y() <= r.max.y() + tol,
               "(%g, %g) outside the battlefield: %s", p.x(), p.y(), what.c_str());
  }
  // Recomputed here, brute force, not read from the plan.
  FUZZ_CHECK(clearMargin(field, plan.path) > 0.0, "a found path enters a kill zone: %s",
             what.c_str());
  FUZZ_CHECK(plan.minRadarMargin > 0.0, "minRadarMargin %g", plan.minRadarMargin);
  FUZZ_CHECK(std::isfinite(plan.total) && plan.total >= 0.0, "J = %g: %s", plan.total,
             what.c_str());
  FUZZ_CHECK(std::isfinite(plan.cost.fuel) && std::isfinite(plan.cost.threat()),
             "cost parts fuel %g threat %g: %s", plan.cost.fuel, plan.cost.threat(), what.c_str());
  return 0;
}
