#pragma once
/// What a lone UAV's world and a team's share about the scenario's timed events and the kill
/// zones around a UAV: the events' text, the threat change an event makes, the kill zone a
/// UAV is inside, and the hash of a world's state.
#include <cstdint>
#include <optional>
#include <string>

#include "planner/planner.h"
#include "scenario/scenario.h"

namespace uav::sim {

/// "radar R7 appears", "threat S2 is removed", "k changes to 0.3", "UAV U2 is lost", ...
std::string describe(const ThreatEvent& e);

/// The change of the threat field an event makes: set for add_radar, add_sam and
/// remove_threat, nullopt for the others.
std::optional<planner::ThreatChange> threatChangeOf(const ThreatEvent& e);

/// The radar whose kill zone holds `p` deepest, strictly beyond rounding (the battlefield's
/// tolerance); null when none does. A UAV on a kill circle plans away from it, as a start on a
/// circle does (plan.h, endsInKillZone).
const planner::Radar* deepestKillZone(const planner::ThreatField& field, const Vec2& p);

/// FNV-1a over the raw bits of values: equal states hash equal on every run of this binary.
struct StateHash {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void num(double v) { bytes(&v, sizeof v); }
  void num(int64_t v) { bytes(&v, sizeof v); }
};

}  // namespace uav::sim
