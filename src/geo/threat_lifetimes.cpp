#include "geo/threat_lifetimes.h"

#include <map>
#include <set>

namespace uav::geo {

namespace {

ThreatLifetime ofRadar(const planner::Radar& r, double at) {
  ThreatLifetime t;
  t.id = r.id;
  t.position = r.position;
  t.radiusKm = r.killRadius;
  t.gain = r.gain;
  t.appearsS = at;
  return t;
}

ThreatLifetime ofSam(const planner::SamSite& s, double at) {
  ThreatLifetime t;
  t.sam = true;
  t.id = s.id;
  t.position = s.position;
  t.radiusKm = s.range;
  t.relativeHeightKm = s.relativeHeight;
  t.gain = s.gain;
  t.appearsS = at;
  return t;
}

}  // namespace

std::vector<ThreatLifetime> threatLifetimes(const sim::Scenario& scenario) {
  std::vector<ThreatLifetime> out;
  std::map<std::string, int> lifetimes;   // of each id so far
  std::map<std::string, size_t> current;  // id -> index in out of its open lifetime
  std::set<std::string> featureIds;
  auto add = [&](ThreatLifetime t) {
    t.lifetime = ++lifetimes[t.id];
    t.featureId = t.lifetime == 1 ? t.id : t.id + "#" + std::to_string(t.lifetime);
    // A threat may itself be called "R7#2": then the second lifetime of R7 takes the next free
    // number, so that feature ids stay unique.
    for (int n = t.lifetime + 1; featureIds.count(t.featureId); ++n)
      t.featureId = t.id + "#" + std::to_string(n);
    featureIds.insert(t.featureId);
    current[t.id] = out.size();
    out.push_back(std::move(t));
  };
  for (const planner::Radar& r : scenario.threats.radars) add(ofRadar(r, 0.0));
  for (const planner::SamSite& s : scenario.threats.sams) add(ofSam(s, 0.0));
  for (const sim::ThreatEvent& e : scenario.events) {
    switch (e.kind) {
      case sim::ThreatEvent::Kind::AddRadar:
        add(ofRadar(e.radar, e.atTime));
        break;
      case sim::ThreatEvent::Kind::AddSam:
        add(ofSam(e.sam, e.atTime));
        break;
      case sim::ThreatEvent::Kind::Remove:
        // The loader checked that the id is on the field at that moment.
        if (auto it = current.find(e.threatId); it != current.end()) {
          out[it->second].removedS = e.atTime;
          current.erase(it);
        }
        break;
      case sim::ThreatEvent::Kind::SetWeight:  // not a threat
      case sim::ThreatEvent::Kind::UavLost:
      case sim::ThreatEvent::Kind::AddTarget:
        break;
    }
  }
  return out;
}

}  // namespace uav::geo
