#include "team/team_report.h"

#include <algorithm>
#include <numbers>

#include "io/atomic_file.h"
#include "sim/json_report.h"
#include "sim/summary.h"

namespace uav::team {

using nlohmann::json;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

json finiteOrNull(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

json idsOf(const TeamWorld& w, const std::vector<int>& uavs) {
  json out = json::array();
  for (int u : uavs) out.push_back(w.uavs()[u].spec.id);
  return out;
}

json targetIdsOf(const TeamWorld& w, const std::vector<int>& targets) {
  json out = json::array();
  for (int t : targets) out.push_back(w.targetSpecs()[t].id);
  return out;
}

json uavJson(const TeamWorld& w, size_t u) {
  const TeamUav& uav = w.uavs()[u];
  json hits = json::array();
  for (const sim::HitRecord& h : uav.recording.hits)
    hits.push_back({{"target", w.targetSpecs()[h.target].id},
                    {"time_s", h.time},
                    {"position_km", sim::pointJson(h.position)}});
  json plans = json::array();
  for (const sim::Replan& r : uav.recording.replans) {
    json j{{"id", r.id},
           {"time_s", r.time},
           {"reason", std::string(toString(r.reason))},
           {"target", w.targetSpecs()[r.target].id},
           {"kind", r.initialOfLeg ? "initial" : "replanned"},
           {"status", std::string(toString(r.plan.status))},
           {"planning_ms", r.planningMs}};
    if (r.plan.found()) {
      j["cost"] = sim::costJson(r.plan.cost, r.plan.k);
      j["length_km"] = r.plan.length();
    } else {
      j["reason_text"] = r.plan.reason;
    }
    plans.push_back(j);
  }
  json events = json::array();
  for (const sim::EventRecord& e : uav.recording.events)
    events.push_back({{"time_s", e.time}, {"what", e.description}});
  const planner::CostParts& c = uav.flownCost;
  json j{{"id", uav.spec.id},
         {"status", std::string(toString(uav.status))},
         {"status_reason", uav.statusReason},
         {"hits", hits},
         {"replans", plans},
         {"events", events},
         {"track",
          {{"length_km", uav.distanceFlown},
           {"min_radar_margin_km", finiteOrNull(uav.minRadarMargin)},
           {"max_turn_deg_per_km", uav.maxTurnPerKm * kRadToDeg},
           {"max_turn_allowed_deg_per_km", uav.spec.maxTurnRad * kRadToDeg},
           {"cost_fine", sim::costJson(c, w.planner().params().k)}}}};
  if (const auto& d = uav.recording.destroyed) {
    j["destroyed"] = {{"time_s", d->time},
                      {"threat", d->threat},
                      {"position_km", sim::pointJson(d->position)},
                      {"distance_km", d->distance},
                      {"kill_radius_km", d->killRadius}};
  }
  return j;
}

}  // namespace

TeamMeasures measure(const TeamWorld& w) {
  TeamMeasures m;
  m.targets = static_cast<int>(w.targets().size());
  for (const TeamTarget& t : w.targets()) {
    if (!t.hit) continue;
    ++m.targetsHit;
    m.makespanS = std::max(m.makespanS, t.hitTime);
  }
  const double k = w.planner().params().k;
  for (const TeamUav& u : w.uavs()) {
    m.totalCost += u.flownCost.weighted(k);
    if (u.status != UavStatus::Flying && u.status != UavStatus::Done) ++m.uavsLost;
  }
  m.separation = w.separation();
  m.minSeparationKm = m.separation.minimumKm;
  m.separationConflicts = static_cast<int>(m.separation.conflicts.size());
  for (const AttackRecord& a : w.recording().attacks) {
    if (a.uavs.size() < 2) continue;
    m.arrivalSpreadS = std::max(m.arrivalSpreadS, a.spreadS);
    if (!a.withinWindow) ++m.attacksOutsideWindow;
  }
  return m;
}

json teamSummaryJson(const TeamWorld& w) {
  const TeamRecording& rec = w.recording();
  const TeamMeasures m = measure(w);
  json conflicts = json::array();
  for (const SeparationConflict& c : m.separation.conflicts)
    conflicts.push_back({{"uavs", {w.uavs()[c.a].spec.id, w.uavs()[c.b].spec.id}},
                         {"from_s", c.fromS},
                         {"to_s", c.toS},
                         {"closest_km", c.closestKm},
                         {"closest_at_s", c.closestAtS}});
  json attacks = json::array();
  for (const AttackRecord& a : rec.attacks)
    attacks.push_back({{"target", w.targetSpecs()[a.target].id},
                       {"uavs", idsOf(w, a.uavs)},
                       {"arrivals_s", a.arrivalsS},
                       {"spread_s", a.spreadS},
                       {"window_s", w.targetSpecs()[a.target].windowS},
                       {"within_window", a.withinWindow},
                       {"time_s", a.timeS}});
  json targets = json::array();
  for (size_t i = 0; i < w.targets().size(); ++i) {
    const TeamTarget& t = w.targets()[i];
    targets.push_back({{"id", w.targetSpecs()[i].id},
                       {"required_uavs", w.targetSpecs()[i].requiredUavs},
                       {"hit", t.hit},
                       {"hit_time_s", t.hit ? json(t.hitTime) : json(nullptr)},
                       {"attacked_by", idsOf(w, t.attackedBy)},
                       {"final_position_km", sim::pointJson(t.position)}});
  }
  json moves = json::array();
  for (const sim::TargetMoveRecord& mv : rec.moves)
    moves.push_back({{"target", w.targetSpecs()[mv.target].id},
                     {"time_s", mv.time},
                     {"from_km", sim::pointJson(mv.from)},
                     {"to_km", sim::pointJson(mv.to)},
                     {"seen", mv.seen},
                     {"seen_time_s", mv.seen ? json(mv.seenTime) : json(nullptr)}});
  json events = json::array();
  for (const sim::EventRecord& e : rec.events)
    events.push_back({{"time_s", e.time}, {"what", e.description}});
  double allocationMs = 0.0;
  for (const AllocationRecord& a : rec.allocations) allocationMs += a.allocationMs;
  json uavs = json::array();
  for (size_t u = 0; u < w.uavs().size(); ++u) uavs.push_back(uavJson(w, u));
  const sim::TeamSpec& spec = w.scenario().team;
  return {
      {"scenario", w.scenario().name},
      {"method", std::string(toString(w.scenario().planner.method))},
      {"outcome", std::string(toString(w.outcome()))},
      {"outcome_reason", rec.outcomeReason},
      {"sim_time_s", w.time()},
      {"steps", w.steps()},
      {"dt_s", w.scenario().sim.dt},
      {"team",
       {{"uavs", w.uavs().size()},
        {"objective", spec.objective == sim::TeamObjective::Makespan ? "makespan" : "total_cost"},
        {"targets_hit", m.targetsHit},
        {"targets", m.targets},
        {"makespan_s", m.makespanS},
        {"total_cost", m.totalCost},
        {"uavs_lost", m.uavsLost},
        {"min_separation_km", finiteOrNull(m.minSeparationKm)},
        {"min_separation_wanted_km", spec.minSeparationKm},
        {"separation_conflicts", conflicts},
        {"arrival_spread_s", m.arrivalSpreadS},
        {"attacks_outside_window", m.attacksOutsideWindow},
        {"allocations", rec.allocations.size()},
        {"allocation_ms", allocationMs}}},
      {"uavs", uavs},
      {"targets", targets},
      {"attacks", attacks},
      {"target_moves", moves},
      {"events", events},
      {"final_state_hash", std::to_string(w.stateHash())}};
}

json allocationsJson(const TeamWorld& w) {
  json out = json::array();
  for (const AllocationRecord& a : w.recording().allocations) {
    json costs = json::array();
    for (const auto& perUav : a.costs) {
      json rows = json::array();
      for (const auto& row : perUav) {
        json r = json::array();
        for (double c : row) r.push_back(finiteOrNull(c));
        rows.push_back(r);
      }
      costs.push_back(rows);
    }
    json routes = json::object();
    for (size_t i = 0; i < a.uavs.size(); ++i)
      routes[w.uavs()[a.uavs[i]].spec.id] = targetIdsOf(w, a.routes[i]);
    out.push_back({{"time_s", a.time},
                   {"cause", a.cause},
                   {"method", a.method},
                   {"uavs", idsOf(w, a.uavs)},
                   {"slots", targetIdsOf(w, a.targets)},
                   {"costs", costs},
                   {"routes", routes},
                   {"unassigned", targetIdsOf(w, a.unassigned)},
                   {"value", finiteOrNull(a.value)},
                   {"allocation_ms", a.allocationMs}});
  }
  return {{"scenario", w.scenario().name},
          {"costs_are", w.scenario().team.objective == sim::TeamObjective::Makespan
                            ? "flight time, s"
                            : "J at the planner's k"},
          {"allocations", out}};
}

std::string uavTrackCsv(const TeamWorld& w, size_t u) {
  return sim::trackCsv(w.uavs()[u].recording.track, w.targetSpecs());
}

json uavPlansJson(const TeamWorld& w, size_t u) {
  json plans = json::array();
  for (const sim::Replan& r : w.uavs()[u].recording.replans)
    plans.push_back(sim::replanPlanJson(r, w.targetSpecs()));
  return {{"scenario", w.scenario().name}, {"uav", w.uavs()[u].spec.id}, {"plans", plans}};
}

void writeTeamRunOutputs(const TeamWorld& w, const std::string& dir, const json& summaryExtras) {
  io::ensureDirectory(dir);
  for (size_t u = 0; u < w.uavs().size(); ++u) {
    const std::string& id = w.uavs()[u].spec.id;
    io::writeFileAtomically(dir + "/track-" + id + ".csv", uavTrackCsv(w, u));
    io::writeFileAtomically(dir + "/plans-" + id + ".json", uavPlansJson(w, u).dump() + "\n");
  }
  io::writeFileAtomically(dir + "/allocations.json", allocationsJson(w).dump(1) + "\n");
  // Last, so that a summary is never beside a part of the record.
  json summary = teamSummaryJson(w);
  for (const auto& [key, value] : summaryExtras.items()) summary[key] = value;
  io::writeFileAtomically(dir + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace uav::team
