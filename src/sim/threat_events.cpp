#include "sim/threat_events.h"

#include <sstream>

namespace uav::sim {

std::string describe(const ThreatEvent& e) {
  std::ostringstream o;
  switch (e.kind) {
    case ThreatEvent::Kind::AddRadar:
      o << "radar " << e.radar.id << " appears";
      break;
    case ThreatEvent::Kind::AddSam:
      o << "SAM site " << e.sam.id << " appears";
      break;
    case ThreatEvent::Kind::Remove:
      o << "threat " << e.threatId << " is removed";
      break;
    case ThreatEvent::Kind::SetWeight:
      o << "k changes to " << e.k;
      break;
    case ThreatEvent::Kind::UavLost:
      o << "UAV " << e.uavId << " is lost";
      break;
    case ThreatEvent::Kind::AddTarget:
      o << "target " << e.target.id << " appears";
      break;
  }
  return o.str();
}

std::optional<planner::ThreatChange> threatChangeOf(const ThreatEvent& e) {
  planner::ThreatChange c;
  switch (e.kind) {
    case ThreatEvent::Kind::AddRadar:
      c.kind = planner::ThreatChange::Kind::AddRadar;
      c.radar = e.radar;
      return c;
    case ThreatEvent::Kind::AddSam:
      c.kind = planner::ThreatChange::Kind::AddSam;
      c.sam = e.sam;
      return c;
    case ThreatEvent::Kind::Remove:
      c.kind = planner::ThreatChange::Kind::Remove;
      c.id = e.threatId;
      return c;
    case ThreatEvent::Kind::SetWeight:
    case ThreatEvent::Kind::UavLost:
    case ThreatEvent::Kind::AddTarget:
      break;
  }
  return std::nullopt;
}

const planner::Radar* deepestKillZone(const planner::ThreatField& field, const Vec2& p) {
  const double tol = field.battlefield.tolerance();
  const planner::Radar* by = nullptr;
  double worst = -tol;
  for (const planner::Radar& r : field.radars) {
    const double margin = planner::killMargin((p - r.position).norm(), r.killRadius);
    if (margin < worst) {
      worst = margin;
      by = &r;
    }
  }
  return by;
}

}  // namespace uav::sim
