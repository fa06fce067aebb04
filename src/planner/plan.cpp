#include "planner/plan.h"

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
  }
  return "unknown";
}

}  // namespace uav::planner
