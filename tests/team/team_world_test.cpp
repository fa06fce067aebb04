// The team's world on the shipped team scenarios and on variations of them: who attacks what,
// what happens at a loss, a pop-up, a new target, a simultaneous attack and crossing routes,
// all recorded, and deterministic.
#include "team/team_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/read_file.h"
#include "sim/world.h"
#include "team/team_report.h"

namespace uav::team {
namespace {

sim::Scenario load(const std::string& name, const std::string& patch = "{}") {
  nlohmann::json doc = nlohmann::json::parse(io::readWholeFile("scenarios/" + name + ".json"));
  doc.merge_patch(nlohmann::json::parse(patch));
  return sim::parseScenario(doc.dump(), name + ".json");
}

const TeamUav& uavNamed(const TeamWorld& w, const std::string& id) {
  for (const TeamUav& u : w.uavs())
    if (u.spec.id == id) return u;
  throw std::runtime_error("no UAV " + id);
}

/// What must hold after every team run: kill zones kept (unless destroyed), turn limits kept,
/// every hit target attacked by as many UAVs as it needs.
void expectSafeAndWithinLimits(const TeamWorld& w) {
  const double tol = w.planner().field().battlefield.tolerance();
  for (const TeamUav& u : w.uavs()) {
    if (u.status != UavStatus::Destroyed) {
      EXPECT_GE(u.minRadarMargin, -tol) << u.spec.id;
    }
    EXPECT_LE(u.maxTurnPerKm, u.spec.maxTurnRad * (1 + 1e-9)) << u.spec.id;
  }
  for (size_t i = 0; i < w.targets().size(); ++i) {
    const TeamTarget& t = w.targets()[i];
    if (!t.hit) continue;
    EXPECT_EQ(static_cast<int>(t.attackedBy.size()), w.targetSpecs()[i].requiredUavs);
    std::vector<int> by = t.attackedBy;
    std::sort(by.begin(), by.end());
    EXPECT_EQ(std::unique(by.begin(), by.end()), by.end()) << "one UAV attacked twice";
  }
}

TEST(TeamWorld, ThePapersFieldWithThreeUavsHitsEverySixTargets) {
  TeamWorld w(load("team-paper-three-uavs"));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  expectSafeAndWithinLimits(w);
  // Every UAV attacks something: the makespan is shared out.
  for (const TeamUav& u : w.uavs()) EXPECT_FALSE(u.recording.hits.empty()) << u.spec.id;
  // The allocation was decided at the start and again at every move seen and every hit.
  const TeamRecording& rec = w.recording();
  ASSERT_FALSE(rec.allocations.empty());
  EXPECT_EQ(rec.allocations.front().cause, "start");
  EXPECT_EQ(rec.allocations.front().time, 0.0);
  int moved = 0, hit = 0;
  for (const AllocationRecord& a : rec.allocations) {
    moved += a.cause.find("moved") != std::string::npos;
    hit += a.cause.find("hit") != std::string::npos;
    // The cost matrix is UAVs x (position + slots) x slots; the routes cover every slot.
    ASSERT_EQ(a.costs.size(), a.uavs.size());
    for (const auto& perUav : a.costs) {
      ASSERT_EQ(perUav.size(), a.targets.size() + 1);
      for (const auto& row : perUav) EXPECT_EQ(row.size(), a.targets.size());
    }
    size_t routed = 0;
    for (const auto& r : a.routes) routed += r.size();
    EXPECT_EQ(routed + a.unassigned.size(), a.targets.size()) << a.cause;
  }
  EXPECT_EQ(moved, 6);  // six targets, each moved once and seen
  EXPECT_GE(hit, 5);    // the last hit ends the run
  // The separation of the flown tracks is kept.
  EXPECT_GE(w.separation().minimumKm, w.scenario().team.minSeparationKm);
}

TEST(TeamWorld, RunsAreDeterministic) {
  TeamWorld a(load("team-popup-loss")), b(load("team-popup-loss"));
  a.run();
  b.run();
  EXPECT_EQ(a.recording().stateHashes, b.recording().stateHashes);
  EXPECT_EQ(teamSummaryJson(a)["final_state_hash"], teamSummaryJson(b)["final_state_hash"]);
  EXPECT_EQ(uavTrackCsv(a, 1), uavTrackCsv(b, 1));
}

TEST(TeamWorld, APopUpRadarDestroysOneUavAndTheOthersTakeOverItsTargets) {
  TeamWorld w(load("team-popup-loss"));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  expectSafeAndWithinLimits(w);
  const TeamUav& lost = uavNamed(w, "UAV-3");
  EXPECT_EQ(lost.status, UavStatus::Destroyed);
  ASSERT_TRUE(lost.recording.destroyed.has_value());
  EXPECT_EQ(lost.recording.destroyed->threat, "P1");
  EXPECT_EQ(lost.recording.destroyed->time, 6000.0);
  EXPECT_LT(lost.recording.destroyed->distance, lost.recording.destroyed->killRadius);
  // Before the loss UAV-3 had targets; the allocation at the loss leaves it out and gives
  // them to the others, who hit every target.
  bool hadTargets = false, decidedWithout = false;
  for (const AllocationRecord& a : w.recording().allocations) {
    const bool withIt = std::find(a.uavs.begin(), a.uavs.end(), 2) != a.uavs.end();
    if (withIt && !a.routes[std::find(a.uavs.begin(), a.uavs.end(), 2) - a.uavs.begin()].empty())
      hadTargets = true;
    if (a.time == 6000.0) {
      EXPECT_NE(a.cause.find("UAV-3 destroyed"), std::string::npos) << a.cause;
      EXPECT_FALSE(withIt);
      decidedWithout = true;
    }
  }
  EXPECT_TRUE(hadTargets);
  EXPECT_TRUE(decidedWithout);
  EXPECT_TRUE(lost.recording.hits.empty());
  // Without the pop-up the same team loses no UAV.
  TeamWorld calm(load("team-popup-loss", R"({"events": null})"));
  calm.run();
  for (const TeamUav& u : calm.uavs()) EXPECT_NE(u.status, UavStatus::Destroyed);
}

TEST(TeamWorld, ALostUavsTargetsAreTakenOver) {
  TeamWorld w(load("team-paper-three-uavs",
                   R"({"events": [{"at_s": 3000, "type": "uav_lost", "uav": "UAV-1"}]})"));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  const TeamUav& lost = uavNamed(w, "UAV-1");
  EXPECT_EQ(lost.status, UavStatus::Lost);
  // Its track ends where it was lost.
  ASSERT_FALSE(lost.recording.track.empty());
  EXPECT_LE(lost.recording.track.back().time, 3000.0 + w.scenario().sim.dt);
  for (const TeamTarget& t : w.targets())
    EXPECT_EQ(std::count(t.attackedBy.begin(), t.attackedBy.end(), 0), 0);
}

TEST(TeamWorld, ATargetThatAppearsIsAllocatedAndHit) {
  TeamWorld w(load("team-paper-three-uavs",
                   R"({"events": [{"at_s": 5000, "type": "add_target",
                       "target": {"id": "T7", "position_km": [2000, 3700]}}]})"));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  ASSERT_EQ(w.targets().size(), 7u);
  EXPECT_EQ(w.targetSpecs()[6].id, "T7");
  EXPECT_TRUE(w.targets()[6].hit);
  EXPECT_GE(w.targets()[6].hitTime, 5000.0);
  bool decided = false;
  for (const AllocationRecord& a : w.recording().allocations)
    decided = decided || (a.time == 5000.0 && a.cause.find("T7 appeared") != std::string::npos);
  EXPECT_TRUE(decided);
}

TEST(TeamWorld, TheUavsATargetNeedsArriveWithinItsWindow) {
  TeamWorld w(load("team-simultaneous-attack"));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  expectSafeAndWithinLimits(w);
  const AttackRecord* joint = nullptr;
  for (const AttackRecord& a : w.recording().attacks)
    if (w.targetSpecs()[a.target].id == "T1") joint = &a;
  ASSERT_NE(joint, nullptr);
  ASSERT_EQ(joint->uavs.size(), 2u);
  EXPECT_NE(joint->uavs[0], joint->uavs[1]);
  EXPECT_TRUE(joint->withinWindow);
  EXPECT_LE(joint->spreadS, 10.0);
  EXPECT_GE(w.separation().minimumKm, w.scenario().team.minSeparationKm);
  // With UAV-2 starting much nearer T1: it waits (circling) for its partner and they still
  // strike within the window; given a window of a day instead, it strikes at once, 45 min
  // before the other. What the timing does is measured, not assumed.
  const std::string nearer = R"({"uavs": [{"id": "UAV-1", "start_km": [100, 550], "heading_deg": 0,
      "speed_range_km_s": [0.2, 0.3], "speed_km_s": 0.25, "max_turn_deg_per_km": 60,
      "hit_radius_km": 2},
     {"id": "UAV-2", "start_km": [650, 950], "heading_deg": -30, "speed_range_km_s": [0.2, 0.3],
      "speed_km_s": 0.25, "max_turn_deg_per_km": 60, "hit_radius_km": 2},
     {"id": "UAV-3", "start_km": [50, 50], "heading_deg": 0, "speed_km_s": 0.25,
      "max_turn_deg_per_km": 60, "hit_radius_km": 2}]})";
  for (const double window : {10.0, 86400.0}) {
    nlohmann::json patch = nlohmann::json::parse(nearer);
    patch["targets"] = nlohmann::json::parse(
        io::readWholeFile("scenarios/team-simultaneous-attack.json"))["targets"];
    patch["targets"][0]["window_s"] = window;
    TeamWorld v(load("team-simultaneous-attack", patch.dump()));
    EXPECT_EQ(v.run(), TeamOutcome::AllTargetsHit);
    const AttackRecord& first = v.recording().attacks.front();
    ASSERT_EQ(first.uavs.size(), 2u);
    if (window == 10.0) {
      EXPECT_LE(first.spreadS, 10.0);
    } else {
      EXPECT_GT(first.spreadS, 1000.0);
    }
  }
}

TEST(TeamWorld, CrossingRoutesKeepTheirSeparationByTiming) {
  TeamWorld w(load("team-crossing-routes"));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  expectSafeAndWithinLimits(w);
  EXPECT_GE(w.separation().minimumKm, 5.0);
  EXPECT_TRUE(w.separation().conflicts.empty());
  // The waits did it: with no separation wanted, nobody waits and two UAVs come closer.
  TeamWorld free(load("team-crossing-routes", R"({"team": {"min_separation_km": 0}})"));
  free.run();
  EXPECT_LT(free.separation().minimumKm, 5.0);
}

/// A fast UAV whose way to the one target passes where a slow one with nothing to attack
/// circles (the slow one waits for a target still to come, so it does not leave).
sim::Scenario idleUavInTheWay(double minSeparationKm) {
  const std::string json = R"({
    "name": "idle-in-the-way", "battlefield": {"min_km": [0, 0], "max_km": [200, 200]},
    "uavs": [
      {"id": "FAST", "start_km": [20, 100], "heading_deg": 0, "speed_km_s": 0.4,
       "max_turn_deg_per_km": 60, "hit_radius_km": 2},
      {"id": "SLOW", "start_km": [100, 100], "heading_deg": 90, "speed_km_s": 0.1,
       "max_turn_deg_per_km": 60, "hit_radius_km": 2}],
    "team": {"objective": "makespan", "min_separation_km": )" +
                           std::to_string(minSeparationKm) + R"(},
    "threats": {"radars": [{"id": "R1", "position_km": [100, 20], "kill_radius_km": 5}]},
    "targets": [{"id": "T1", "position_km": [180, 100]}],
    "events": [{"at_s": 3000, "type": "add_target",
                "target": {"id": "T2", "position_km": [100, 170]}}],
    "sim": {"dt_s": 2, "time_limit_s": 20000}})";
  return sim::parseScenario(json, "idle-in-the-way.json");
}

TEST(TeamWorld, AUavWithNothingToAttackMovesAsideOfAnothersWay) {
  TeamWorld w(idleUavInTheWay(3.0));
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  expectSafeAndWithinLimits(w);
  // FAST takes T1 (the makespan's choice); SLOW, circling on FAST's way, moved aside of it.
  EXPECT_EQ(uavNamed(w, "FAST").recording.hits.front().target, 0);
  const auto& events = uavNamed(w, "SLOW").recording.events;
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const sim::EventRecord& e) {
    return e.description.find("moves aside") != std::string::npos;
  }));
  EXPECT_GE(w.separation().minimumKm, 3.0);
  EXPECT_TRUE(w.separation().conflicts.empty());
  // Without a separation wanted, SLOW stays where it circles and FAST flies by within 3 km.
  TeamWorld free(idleUavInTheWay(0.0));
  free.run();
  EXPECT_LT(free.separation().minimumKm, 3.0);
}

TEST(TeamWorld, AOneUavFileWithATeamObjectIsATeamOfOne) {
  sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  EXPECT_FALSE(sc.isTeam);
  sc.isTeam = true;  // as "team": {} in the file would make it
  EXPECT_THROW(sim::World{sc}, std::invalid_argument);
  TeamWorld w(sc);
  EXPECT_EQ(w.run(), TeamOutcome::AllTargetsHit);
  ASSERT_EQ(w.uavs().size(), 1u);
  EXPECT_EQ(w.uavs()[0].recording.hits.size(), 3u);
}

}  // namespace
}  // namespace uav::team
