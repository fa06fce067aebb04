#pragma once
/// The threats of a run as the exports list them: one entry per lifetime of a threat, from the
/// moment it is on the field (0 for the scenario's threats, an add event's time for a pop-up)
/// to its remove_threat event, if any. An id removed and added again has a second lifetime.
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace uav::geo {

struct ThreatLifetime {
  bool sam = false;
  std::string id;         ///< the threat's id in the scenario: "R7"
  int lifetime = 1;       ///< 1 for the id's first time on the field, 2 for its second, ...
  std::string featureId;  ///< unique among the run's lifetimes: "R7", then "R7#2"
  planner::Vec2 position{0.0, 0.0};  ///< km
  double radiusKm = 0.0;             ///< kill radius (radar) or engagement range (SAM)
  double relativeHeightKm = 0.0;     ///< SAM
  double gain = 0.0;                 ///< km^4 (radar), dimensionless (SAM)
  double appearsS = 0.0;             ///< s from the mission's start
  std::optional<double> removedS;    ///< s, when a remove_threat event ends it
};

/// The scenario's radars, then its SAM sites, then the threats its events add, in event order.
std::vector<ThreatLifetime> threatLifetimes(const sim::Scenario& scenario);

}  // namespace uav::geo
