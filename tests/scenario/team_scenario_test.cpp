// A team's scenario keys (docs/scenario-format.md, "uavs", "team", required_uavs, uav_lost,
// add_target): read, defaulted, and every problem named with its path.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace uav::sim {
namespace {

const char* const kTeam = R"({
  "name": "team",
  "battlefield": {"min_km": [0, 0], "max_km": [1000, 1000]},
  "uavs": [
    {"id": "A", "start_km": [0, 0], "speed_km_s": 0.25, "max_turn_deg_per_km": 60,
     "hit_radius_km": 2},
    {"id": "B", "start_km": [0, 900], "speed_km_s": 0.3, "max_turn_deg_per_km": 30,
     "hit_radius_km": 3, "speed_range_km_s": [0.2, 0.35], "heading_deg": 90}
  ],
  "threats": {"radars": [{"id": "R1", "position_km": [500, 500], "kill_radius_km": 100}]},
  "targets": [{"id": "T1", "position_km": [900, 900], "required_uavs": 2, "window_s": 20},
              {"id": "T2", "position_km": [900, 100]}]
})";

std::string patched(const std::string& patch) {
  nlohmann::json doc = nlohmann::json::parse(kTeam);
  doc.merge_patch(nlohmann::json::parse(patch));
  return doc.dump(2);
}

std::vector<std::string> problemsOf(const std::string& text) {
  try {
    parseScenario(text, "x.json");
  } catch (const io::InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "accepted, expected problems:\n" << text;
  return {};
}

bool hasProblem(const std::vector<std::string>& problems,
                std::initializer_list<std::string> parts) {
  for (const auto& p : problems) {
    bool all = true;
    for (const auto& part : parts) all = all && p.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

#define EXPECT_PROBLEM(text, ...)                                         \
  do {                                                                    \
    const auto problems = problemsOf(text);                               \
    EXPECT_TRUE(hasProblem(problems, {__VA_ARGS__})) << joined(problems); \
  } while (0)

TEST(TeamScenario, UavsAndTheirKeysAreRead) {
  const Scenario sc = parseScenario(kTeam, "x.json");
  EXPECT_TRUE(sc.isTeam);
  ASSERT_EQ(sc.uavs.size(), 2u);
  EXPECT_EQ(sc.uavs[0].id, "A");
  EXPECT_EQ(sc.uavs[1].id, "B");
  EXPECT_DOUBLE_EQ(sc.uavs[1].speed, 0.3);
  EXPECT_DOUBLE_EQ(sc.uavs[1].minSpeed, 0.2);
  EXPECT_DOUBLE_EQ(sc.uavs[1].maxSpeed, 0.35);
  // Without a range, the UAV flies its one speed.
  EXPECT_DOUBLE_EQ(sc.uavs[0].minSpeed, 0.25);
  EXPECT_DOUBLE_EQ(sc.uavs[0].maxSpeed, 0.25);
  EXPECT_NEAR(sc.uavs[1].headingRad, std::numbers::pi / 2, 1e-12);
  // `uav` is the first of the team, for the one-UAV tools.
  EXPECT_EQ(sc.uav.id, "A");
  EXPECT_EQ(sc.uav.start, sc.uavs[0].start);
  EXPECT_EQ(sc.targets[0].requiredUavs, 2);
  EXPECT_DOUBLE_EQ(sc.targets[0].windowS, 20.0);
  EXPECT_EQ(sc.targets[1].requiredUavs, 1);
  EXPECT_DOUBLE_EQ(sc.targets[1].windowS, 10.0);
  // The connectors turn no sharper than the UAV that turns least.
  EXPECT_NEAR(sc.planner.apf.maxTurn, 30.0 * std::numbers::pi / 180.0 * sc.planner.apf.step, 1e-12);
  // The team's defaults.
  EXPECT_EQ(sc.team.objective, TeamObjective::TotalCost);
  EXPECT_DOUBLE_EQ(sc.team.minSeparationKm, 1.0);
  EXPECT_EQ(sc.team.sensing, TeamSensing::Shared);
  EXPECT_EQ(sc.team.allocation, TeamAllocationMethod::Auto);
}

TEST(TeamScenario, TheTeamObjectIsRead) {
  const Scenario sc = parseScenario(
      patched(R"({"team": {"objective": "makespan", "min_separation_km": 5, "sensing": "private",
                           "allocation": "fast"}})"),
      "x.json");
  EXPECT_EQ(sc.team.objective, TeamObjective::Makespan);
  EXPECT_DOUBLE_EQ(sc.team.minSeparationKm, 5.0);
  EXPECT_EQ(sc.team.sensing, TeamSensing::Private);
  EXPECT_EQ(sc.team.allocation, TeamAllocationMethod::Fast);
  EXPECT_PROBLEM(patched(R"({"team": {"objective": "fastest"}})"), "team.objective",
                 "\"total_cost\"");
  EXPECT_PROBLEM(patched(R"({"team": {"min_separation_km": -1}})"), "team.min_separation_km");
  EXPECT_PROBLEM(patched(R"({"team": {"separation_km": 1}})"), "team", "separation_km");
}

TEST(TeamScenario, AOneUavFileIsNotATeamAndHasOneUav) {
  nlohmann::json doc = nlohmann::json::parse(kTeam);
  doc.erase("uavs");
  doc["uav"] = {{"start_km", {0, 0}},
                {"speed_km_s", 0.25},
                {"max_turn_deg_per_km", 60},
                {"hit_radius_km", 2}};
  doc["targets"][0].erase("required_uavs");
  const Scenario sc = parseScenario(doc.dump(), "x.json");
  EXPECT_FALSE(sc.isTeam);
  ASSERT_EQ(sc.uavs.size(), 1u);
  EXPECT_EQ(sc.uavs[0].start, sc.uav.start);
  // A team object, or an event of a team, makes it a team of one.
  doc["team"] = nlohmann::json::object();
  EXPECT_TRUE(parseScenario(doc.dump(), "x.json").isTeam);
  doc.erase("team");
  doc["events"] = {{{"at_s", 10},
                    {"type", "add_target"},
                    {"target", {{"id", "T9"}, {"position_km", {100, 900}}}}}};
  EXPECT_TRUE(parseScenario(doc.dump(), "x.json").isTeam);
  // A target that needs two UAVs, with one.
  doc.erase("events");
  doc["targets"][0]["required_uavs"] = 2;
  EXPECT_PROBLEM(doc.dump(), "targets[0].required_uavs", "2 UAVs at once", "has 1 UAV");
}

TEST(TeamScenario, UavAndUavsTogetherOrNeitherAreProblems) {
  EXPECT_PROBLEM(patched(R"({"uav": {"start_km": [0, 0]}})"), "uavs", "either");
  nlohmann::json doc = nlohmann::json::parse(kTeam);
  doc.erase("uavs");
  EXPECT_PROBLEM(doc.dump(), "uav");
  EXPECT_PROBLEM(patched(R"({"uavs": []})"), "uavs", "0 UAVs", "expected 1 to 100");
}

TEST(TeamScenario, UavProblemsNameTheUav) {
  nlohmann::json doc = nlohmann::json::parse(kTeam);
  doc["uavs"][1]["id"] = "A";
  EXPECT_PROBLEM(doc.dump(), "uavs[1].id", "already the id of uavs[0]");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][1]["id"] = "B/2";
  EXPECT_PROBLEM(doc.dump(), "uavs[1].id", "letters, digits");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][1].erase("id");
  EXPECT_PROBLEM(doc.dump(), "uavs[1]", "id");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][1]["start_km"] = {520, 520};
  EXPECT_PROBLEM(doc.dump(), "uavs[1].start_km", "UAV \"B\"", "kill zone of radar \"R1\"");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][0]["start_km"] = {-5, 0};
  EXPECT_PROBLEM(doc.dump(), "uavs[0].start_km", "outside the battlefield");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][1]["speed_range_km_s"] = {0.31, 0.4};
  EXPECT_PROBLEM(doc.dump(), "uavs[1].speed_range_km_s", "does not hold speed_km_s 0.3");
  doc["uavs"][1]["speed_range_km_s"] = {0.4, 0.2};
  EXPECT_PROBLEM(doc.dump(), "uavs[1].speed_range_km_s", "0 < min <= max");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][1]["start_km"] = {0.5, 0};
  EXPECT_PROBLEM(doc.dump(), "uavs[1].start_km", "0.5 km from the start of UAV \"A\"",
                 "min_separation_km (1 km)");
  doc = nlohmann::json::parse(kTeam);
  doc["uavs"][0]["speed_range_km_s"] = {0.2, 0.3};
  doc["uavs"][0]["bogus"] = 1;
  EXPECT_PROBLEM(doc.dump(), "uavs[0]", "bogus");
}

TEST(TeamScenario, RequiredUavsAreAtMostTheTeam) {
  nlohmann::json doc = nlohmann::json::parse(kTeam);
  doc["targets"][0]["required_uavs"] = 3;
  EXPECT_PROBLEM(doc.dump(), "targets[0].required_uavs", "3 UAVs at once", "has 2 UAVs");
  doc["targets"][0]["required_uavs"] = 0;
  EXPECT_PROBLEM(doc.dump(), "targets[0].required_uavs");
  doc["targets"][0]["required_uavs"] = 2;
  doc["targets"][0]["window_s"] = -1;
  EXPECT_PROBLEM(doc.dump(), "targets[0].window_s");
}

TEST(TeamScenario, TeamEventsAreReadAndChecked) {
  const std::string events = R"({"events": [
      {"at_s": 100, "type": "uav_lost", "uav": "B"},
      {"at_s": 50, "type": "add_target",
       "target": {"id": "T3", "position_km": [100, 500], "required_uavs": 2,
                  "moves": [{"at_s": 200, "to_km": [150, 500]}]}}]})";
  const Scenario sc = parseScenario(patched(events), "x.json");
  ASSERT_EQ(sc.events.size(), 2u);  // sorted by time
  EXPECT_EQ(sc.events[0].kind, ThreatEvent::Kind::AddTarget);
  EXPECT_EQ(sc.events[0].target.id, "T3");
  EXPECT_EQ(sc.events[0].target.requiredUavs, 2);
  ASSERT_EQ(sc.events[0].target.moves.size(), 1u);
  EXPECT_EQ(sc.events[1].kind, ThreatEvent::Kind::UavLost);
  EXPECT_EQ(sc.events[1].uavId, "B");

  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 1, "type": "uav_lost", "uav": "C"}]})"),
                 "events[0].uav", "\"C\" is not a UAV", "\"A\", \"B\"");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 1, "type": "uav_lost", "uav": "A"},
                                         {"at_s": 2, "type": "uav_lost", "uav": "A"}]})"),
                 "events[1].uav", "already lost by events[0]");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 9, "type": "add_target",
      "target": {"id": "T1", "position_km": [100, 100]}}]})"),
                 "events[0].target.id", "already the id of targets[0]");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 9, "type": "add_target",
      "target": {"id": "T4", "position_km": [2000, 100]}}]})"),
                 "events[0].target.position_km", "outside the battlefield");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 9, "type": "add_target",
      "target": {"id": "T4", "position_km": [510, 500]}}]})"),
                 "events[0].target.position_km", "kill zone of radar \"R1\"");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 300, "type": "add_target",
      "target": {"id": "T4", "position_km": [100, 100], "moves": [{"at_s": 200, "to_km": [1, 1]}]}}]})"),
                 "events[0].target.moves[0].at_s", "before the target appears");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 9, "type": "add_target",
      "target": {"id": "T4", "position_km": [100, 100], "required_uavs": 3}}]})"),
                 "events[0].target.required_uavs", "has 2 UAVs");
  EXPECT_PROBLEM(patched(R"({"events": [{"at_s": 9, "type": "add_target"}]})"), "events[0]",
                 "target");
}

}  // namespace
}  // namespace uav::sim
