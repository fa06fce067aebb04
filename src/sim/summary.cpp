#include "sim/summary.h"

#include <cstdio>
#include <numbers>
#include <string_view>

#include "io/atomic_file.h"
#include "sim/json_report.h"
#include "sim/json_stream.h"

namespace uav::sim {

using nlohmann::json;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

json targetsJson(const World& w) {
  json out = json::array();
  for (size_t i = 0; i < w.targets().size(); ++i) {
    const TargetState& t = w.targets()[i];
    json j{{"id", w.scenario().targets[i].id},
           {"hit", t.hit},
           {"hit_time_s", t.hit ? json(t.hitTime) : json(nullptr)},
           {"hit_position_km", t.hit ? pointJson(t.hitPosition) : json(nullptr)},
           {"moves", t.nextMove},
           {"moves_seen", t.movesSeen},
           {"final_position_km", pointJson(t.position)}};
    out.push_back(j);
  }
  return out;
}

/// Which planner call a replan was: the fields summary.json and plans.json share.
void addReplanIdentity(const std::vector<TargetSpec>& targets, const Replan& r, json& j) {
  j["id"] = r.id;
  j["time_s"] = r.time;
  j["reason"] = std::string(toString(r.reason));
  j["target"] = targets[r.target].id;
  j["kind"] = r.initialOfLeg ? "initial" : "replanned";
}

json replansJson(const World& w) {
  json out = json::array();
  for (const Replan& r : w.recording().replans) {
    json j{{"method", std::string(toString(r.plan.method))},
           {"status", std::string(toString(r.plan.status))},
           {"k", r.plan.k},
           {"from_km", pointJson(r.from)},
           {"goal_km", pointJson(r.goal)},
           {"planning_ms", r.planningMs}};
    addReplanIdentity(w.scenario().targets, r, j);
    if (r.plan.found()) {
      j["cost"] = costJson(r.plan.cost, r.plan.k);
      if (r.plan.costFine) j["cost_fine"] = costJson(*r.plan.costFine, r.plan.k);
      if (!r.plan.fallback.empty()) j["fallback"] = r.plan.fallback;
      j["length_km"] = r.plan.length();
      j["route_edges"] = r.plan.routeEdges.size();
    } else {
      j["reason_text"] = r.plan.reason;
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace

json replanPlanJson(const Replan& r, const std::vector<TargetSpec>& targets) {
  json j = planJson(r.plan, true);
  addReplanIdentity(targets, r, j);
  return j;
}

json summaryJson(const World& w) {
  const Recording& rec = w.recording();
  json phases = json::object();
  for (size_t i = 0; i < kPhaseNames.size(); ++i)
    phases[std::string(kPhaseNames[i]) + "_ms"] = w.phaseMs()[i];
  json moves = json::array();
  for (const TargetMoveRecord& m : rec.moves) {
    moves.push_back({{"target", w.scenario().targets[m.target].id},
                     {"time_s", m.time},
                     {"from_km", pointJson(m.from)},
                     {"to_km", pointJson(m.to)},
                     {"seen", m.seen},
                     {"seen_time_s", m.seen ? json(m.seenTime) : json(nullptr)}});
  }
  json events = json::array();
  for (const EventRecord& e : rec.events)
    events.push_back({{"time_s", e.time}, {"what", e.description}});

  const planner::CostParts& c = w.flownCost();
  json summary{
      {"scenario", w.scenario().name},
      {"method", std::string(toString(w.scenario().planner.method))},
      {"outcome", std::string(toString(w.outcome()))},
      {"outcome_reason", rec.outcomeReason},
      {"sim_time_s", w.time()},
      {"steps", w.steps()},
      {"dt_s", w.scenario().sim.dt},
      {"targets", targetsJson(w)},
      {"replans", replansJson(w)},
      {"target_moves", moves},
      {"events", events},
      {"track",
       {{"length_km", w.distanceFlown()},
        {"threat_cost", c.radar + c.sam},
        {"radar_cost", c.radar},
        {"sam_cost", c.sam},
        {"min_radar_margin_km", w.minRadarMargin()},
        {"max_turn_deg_per_km", w.maxTurnPerKm() * kRadToDeg},
        // The flown track on the comparison's yardstick: costed move by move (each sub-step of
        // at most 1 km), J at the k in force at the end of the run.
        {"cost_fine", costJson(c, w.k())}}},
      {"roadmap_builds", w.roadmapBuilds()},
      {"roadmap_updates", w.roadmapUpdates()},
      {"final_state_hash", std::to_string(w.stateHash())},
      {"phase_ms", phases},
  };
  // Only when it happened, so that every other run's summary keeps its keys.
  if (const auto& d = rec.destroyed) {
    summary["destroyed"] = {{"time_s", d->time},
                            {"threat", d->threat},
                            {"position_km", {d->position.x(), d->position.y()}},
                            {"distance_km", d->distance},
                            {"kill_radius_km", d->killRadius}};
  }
  return summary;
}

std::string trackCsv(const World& w) {
  return trackCsv(w.recording().track, w.scenario().targets);
}

std::string trackCsv(const std::vector<TrackSample>& track,
                     const std::vector<TargetSpec>& targets) {
  std::string out = "time_s,x_km,y_km,heading_deg,target,plan_id\n";
  char line[160];
  for (const TrackSample& s : track) {
    const std::string target = s.target >= 0 ? targets[s.target].id : "";
    std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f,%.4f,%s,%d\n", s.time, s.position.x(),
                  s.position.y(), s.heading * kRadToDeg, target.c_str(), s.planId);
    out += line;
  }
  return out;
}

json plansJson(const World& w, bool withFinalRoadmap) {
  json plans = json::array();
  for (const Replan& r : w.recording().replans)
    plans.push_back(replanPlanJson(r, w.scenario().targets));
  json out{{"scenario", w.scenario().name}, {"plans", plans}};
  if (withFinalRoadmap) out["final_roadmap"] = roadmapJson(w.planner());
  return out;
}

void writePlansJson(const World& w, const std::string& path, bool withFinalRoadmap) {
  io::AtomicFileWriter file(path);
  JsonStreamWriter out([&file](std::string_view piece) { file.write(piece); });
  out.beginObject();  // the keys in plansJson's (sorted) order
  if (withFinalRoadmap) {
    out.key("final_roadmap");
    writeRoadmapJson(out, w.planner());
  }
  out.key("plans");
  out.beginArray();
  for (const Replan& r : w.recording().replans) out.value(replanPlanJson(r, w.scenario().targets));
  out.end();
  out.key("scenario");
  out.value(w.scenario().name);
  out.end();
  file.write("\n");
  file.commit();
}

void writeRunOutputs(const World& world, const std::string& dir, const RunOutputOptions& options) {
  io::ensureDirectory(dir);
  io::writeFileAtomically(dir + "/summary.json", summaryJson(world).dump(2) + "\n");
  io::writeFileAtomically(dir + "/track.csv", trackCsv(world));
  writePlansJson(world, dir + "/plans.json", options.finalRoadmap);
}

}  // namespace uav::sim
