// Scenario loading and validation: every field read and converted, every kind of problem
// reported with its file and JSON path, all problems of a file at once.
#include "scenario/scenario.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace uav::sim {
namespace {

constexpr double kPi = std::numbers::pi;

/// A small valid scenario; tests change it with a JSON merge patch (null deletes a key).
const char* const kMinimal = R"({
  "name": "minimal",
  "battlefield": {"min_km": [0, 0], "max_km": [1000, 1000]},
  "uav": {"start_km": [0, 0], "speed_km_s": 0.25, "max_turn_deg_per_km": 60, "hit_radius_km": 2},
  "threats": {
    "radars": [{"id": "R1", "position_km": [500, 500], "kill_radius_km": 100}],
    "sams": [{"id": "S1", "position_km": [200, 800], "relative_height_km": 5}]
  },
  "targets": [{"id": "T1", "position_km": [900, 900]}]
})";

std::string patched(const std::string& patch) {
  nlohmann::json doc = nlohmann::json::parse(kMinimal);
  doc.merge_patch(nlohmann::json::parse(patch));
  return doc.dump(2);
}

/// The problems of text, which must be rejected.
std::vector<std::string> problemsOf(const std::string& text) {
  try {
    parseScenario(text, "x.json");
  } catch (const uav::io::InputError& e) {
    EXPECT_FALSE(e.problems().empty());
    return e.problems();
  }
  ADD_FAILURE() << "accepted, expected problems:\n" << text;
  return {};
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// True when some problem contains every one of parts.
bool hasProblem(const std::vector<std::string>& problems,
                std::initializer_list<std::string> parts) {
  for (const auto& p : problems) {
    bool all = true;
    for (const auto& part : parts) all = all && p.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

#define EXPECT_PROBLEM(problems, ...) \
  EXPECT_TRUE(hasProblem(problems, {__VA_ARGS__})) << joined(problems)

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Scenario, MoreThreatsThanTheLimitAreOneClearProblem) {
  nlohmann::json j = nlohmann::json::parse(readFile("scenarios/paper-fig4.json"));
  const size_t threats = j["threats"]["radars"].size() + j["threats"]["sams"].size();
  EXPECT_NO_THROW(parseScenario(j.dump(), "f.json", ScenarioLimits{threats}));
  try {
    parseScenario(j.dump(), "f.json", ScenarioLimits{threats - 1});
    FAIL() << "accepted";
  } catch (const uav::io::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0], "f.json: threats: " + std::to_string(threats) +
                                   " radars and SAM sites, more than the " +
                                   std::to_string(threats - 1) +
                                   " a scenario may hold (docs/scenario-format.md, \"Limits\")");
  }
  EXPECT_GE(kMaxThreats, 1000000u);
}

TEST(Scenario, WellFormedAndBadThreatsReadAlike) {
  // The quick reader of well-formed threats and the full one agree: a threat with every field,
  // one with the optional ones left out, and the same threats with an unknown key (read by the
  // full reader, which reports the key and nothing else).
  nlohmann::json j = nlohmann::json::parse(readFile("scenarios/paper-fig4.json"));
  j["threats"]["radars"][0]["gain_km4"] = 2.5e9;
  j["threats"]["sams"][0]["gain"] = 77;
  const Scenario quick = parseScenario(j.dump(), "f.json");
  j["threats"]["radars"][0]["colour"] = "red";
  j["threats"]["sams"][0]["colour"] = "red";
  try {
    parseScenario(j.dump(), "f.json");
    FAIL() << "accepted an unknown key";
  } catch (const uav::io::InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_NE(e.problems()[0].find("threats.radars[0].colour: unknown key"), std::string::npos);
    EXPECT_NE(e.problems()[1].find("threats.sams[0].colour: unknown key"), std::string::npos);
  }
  EXPECT_EQ(quick.threats.radars[0].gain, 2.5e9);
  EXPECT_EQ(quick.threats.sams[0].gain, 77);
  EXPECT_EQ(quick.threats.sams[0].range, 180);
  EXPECT_EQ(quick.threats.radars[1].killRadius, 130);
  EXPECT_EQ(quick.threats.radars[1].position, Vec2(1550, 3150));
}

TEST(Scenario, MinimalIsValid) {
  const Scenario s = parseScenario(kMinimal, "min.json");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.sourcePath, "min.json");
  ASSERT_EQ(s.targets.size(), 1u);
}

TEST(Scenario, FullScenarioRoundTripsEveryField) {
  const Scenario s = parseScenario(R"({
    "name": "full",
    "description": "every field",
    "battlefield": {"min_km": [-100, 0], "max_km": [4000, 3000]},
    "uav": {"start_km": [0, 2500], "heading_deg": -30, "speed_km_s": 0.3,
            "max_turn_deg_per_km": 45, "hit_radius_km": 3, "sensing_range_km": 800},
    "threats": {
      "radars": [{"id": "R1", "position_km": [1000, 1000], "kill_radius_km": 100, "gain_km4": 5e9},
                 {"id": "R2", "position_km": [2000, 1500], "kill_radius_km": 0}],
      "sams": [{"id": "S1", "position_km": [1500, 2000], "relative_height_km": 5, "gain": 50,
                "range_km": 150},
               {"id": "S2", "position_km": [3000, 500], "relative_height_km": 0}]
    },
    "targets": [
      {"id": "T1", "position_km": [3000, 2000],
       "moves": [{"at_s": 2000, "to_km": [3100, 2100]},
                 {"at_s": 3000, "direction_deg": 90, "distance_km": 300}]},
      {"id": "T2", "position_km": [500, 500]}
    ],
    "planner": {"k": 0.7, "radar_gain_km4": 2e10, "sam_gain": 80, "connector_candidates": 5,
                "connector_piece_km": 50, "allow_direct": true,
                "apf": {"xi": 2, "eta": 1e5, "rho0_km": 120, "n": 3, "step_km": 2,
                        "goal_tolerance_km": 2.5, "max_steps": 5000, "stall_window": 100}},
    "events": [
      {"at_s": 8000, "type": "set_k", "k": 0.9},
      {"at_s": 5000, "type": "add_radar",
       "radar": {"id": "R3", "position_km": [2500, 2500], "kill_radius_km": 80}},
      {"at_s": 6000, "type": "add_sam",
       "sam": {"id": "S3", "position_km": [2600, 2600], "relative_height_km": 4, "gain": 20,
               "range_km": 100}},
      {"at_s": 7000, "type": "remove_threat", "id": "R3"}
    ],
    "sim": {"dt_s": 2, "time_limit_s": 50000, "target_order": "least_cost"},
    "render": {"width_px": 800, "height_px": 600, "title": "Full"}
  })",
                                   "full.json");

  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.description, "every field");
  EXPECT_EQ(s.sourcePath, "full.json");
  EXPECT_EQ(s.threats.battlefield.min, Vec2(-100, 0));
  EXPECT_EQ(s.threats.battlefield.max, Vec2(4000, 3000));

  EXPECT_EQ(s.uav.start, Vec2(0, 2500));
  EXPECT_DOUBLE_EQ(s.uav.headingRad, -kPi / 6);
  EXPECT_DOUBLE_EQ(s.uav.speed, 0.3);
  EXPECT_DOUBLE_EQ(s.uav.maxTurnRad, kPi / 4);
  EXPECT_DOUBLE_EQ(s.uav.hitRadius, 3);
  EXPECT_DOUBLE_EQ(s.uav.sensingRange, 800);

  ASSERT_EQ(s.threats.radars.size(), 2u);
  EXPECT_EQ(s.threats.radars[0].id, "R1");
  EXPECT_EQ(s.threats.radars[0].position, Vec2(1000, 1000));
  EXPECT_DOUBLE_EQ(s.threats.radars[0].killRadius, 100);
  EXPECT_DOUBLE_EQ(s.threats.radars[0].gain, 5e9);
  EXPECT_EQ(s.threats.radars[1].id, "R2");
  EXPECT_DOUBLE_EQ(s.threats.radars[1].killRadius, 0);
  EXPECT_DOUBLE_EQ(s.threats.radars[1].gain, 2e10);  // planner.radar_gain_km4
  ASSERT_EQ(s.threats.sams.size(), 2u);
  EXPECT_EQ(s.threats.sams[0].id, "S1");
  EXPECT_EQ(s.threats.sams[0].position, Vec2(1500, 2000));
  EXPECT_DOUBLE_EQ(s.threats.sams[0].relativeHeight, 5);
  EXPECT_DOUBLE_EQ(s.threats.sams[0].gain, 50);
  EXPECT_DOUBLE_EQ(s.threats.sams[0].range, 150);
  EXPECT_DOUBLE_EQ(s.threats.sams[1].relativeHeight, 0);
  EXPECT_DOUBLE_EQ(s.threats.sams[1].gain, 80);  // planner.sam_gain
  EXPECT_DOUBLE_EQ(s.threats.sams[1].range, 0);

  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[0].id, "T1");
  EXPECT_EQ(s.targets[0].position, Vec2(3000, 2000));
  ASSERT_EQ(s.targets[0].moves.size(), 2u);
  EXPECT_DOUBLE_EQ(s.targets[0].moves[0].atTime, 2000);
  ASSERT_TRUE(s.targets[0].moves[0].to.has_value());
  EXPECT_EQ(*s.targets[0].moves[0].to, Vec2(3100, 2100));
  EXPECT_DOUBLE_EQ(s.targets[0].moves[1].atTime, 3000);
  EXPECT_FALSE(s.targets[0].moves[1].to.has_value());
  EXPECT_DOUBLE_EQ(s.targets[0].moves[1].directionRad, kPi / 2);
  EXPECT_DOUBLE_EQ(s.targets[0].moves[1].distance, 300);
  EXPECT_EQ(s.targets[1].id, "T2");
  EXPECT_TRUE(s.targets[1].moves.empty());

  const planner::PlannerParams& p = s.planner;
  EXPECT_DOUBLE_EQ(p.k, 0.7);
  EXPECT_EQ(p.connectorCandidates, 5u);
  EXPECT_DOUBLE_EQ(p.connectorPiece, 50);
  EXPECT_TRUE(p.allowDirect);
  EXPECT_DOUBLE_EQ(p.apf.xi, 2);
  EXPECT_DOUBLE_EQ(p.apf.eta, 1e5);
  EXPECT_DOUBLE_EQ(p.apf.rho0, 120);
  EXPECT_DOUBLE_EQ(p.apf.n, 3);
  EXPECT_DOUBLE_EQ(p.apf.step, 2);
  EXPECT_DOUBLE_EQ(p.apf.goalTolerance, 2.5);
  EXPECT_EQ(p.apf.maxSteps, 5000u);
  EXPECT_EQ(p.apf.stallWindow, 100u);
  EXPECT_DOUBLE_EQ(p.apf.maxTurn, kPi / 2);  // 45 degrees per km over 2 km steps

  // Sorted by time on load.
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].kind, ThreatEvent::Kind::AddRadar);
  EXPECT_DOUBLE_EQ(s.events[0].atTime, 5000);
  EXPECT_EQ(s.events[0].radar.id, "R3");
  EXPECT_EQ(s.events[0].radar.position, Vec2(2500, 2500));
  EXPECT_DOUBLE_EQ(s.events[0].radar.killRadius, 80);
  EXPECT_DOUBLE_EQ(s.events[0].radar.gain, 2e10);
  EXPECT_EQ(s.events[1].kind, ThreatEvent::Kind::AddSam);
  EXPECT_EQ(s.events[1].sam.id, "S3");
  EXPECT_DOUBLE_EQ(s.events[1].sam.relativeHeight, 4);
  EXPECT_DOUBLE_EQ(s.events[1].sam.gain, 20);
  EXPECT_DOUBLE_EQ(s.events[1].sam.range, 100);
  EXPECT_EQ(s.events[2].kind, ThreatEvent::Kind::Remove);
  EXPECT_DOUBLE_EQ(s.events[2].atTime, 7000);
  EXPECT_EQ(s.events[2].threatId, "R3");
  EXPECT_EQ(s.events[3].kind, ThreatEvent::Kind::SetWeight);
  EXPECT_DOUBLE_EQ(s.events[3].atTime, 8000);
  EXPECT_DOUBLE_EQ(s.events[3].k, 0.9);

  EXPECT_DOUBLE_EQ(s.sim.dt, 2);
  EXPECT_DOUBLE_EQ(s.sim.timeLimit, 50000);
  EXPECT_EQ(s.sim.order, TargetOrder::LeastCost);
  EXPECT_EQ(s.render.width, 800);
  EXPECT_EQ(s.render.height, 600);
  EXPECT_EQ(s.render.title, "Full");
}

TEST(Scenario, DefaultsAppliedWhenAbsent) {
  const Scenario s = parseScenario(kMinimal, "min.json");
  const planner::PlannerParams defaults;
  const SimSpec sim;
  const RenderSpec render;
  EXPECT_EQ(s.description, "");
  EXPECT_TRUE(std::isnan(s.uav.headingRad));
  EXPECT_TRUE(std::isinf(s.uav.sensingRange));
  EXPECT_DOUBLE_EQ(s.uav.maxTurnRad, kPi / 3);
  EXPECT_DOUBLE_EQ(s.threats.radars[0].gain, kDefaultRadarGainKm4);
  EXPECT_DOUBLE_EQ(s.threats.sams[0].gain, kDefaultSamGain);
  EXPECT_DOUBLE_EQ(s.threats.sams[0].range, 0);
  EXPECT_DOUBLE_EQ(s.planner.k, defaults.k);
  EXPECT_EQ(s.planner.connectorCandidates, defaults.connectorCandidates);
  EXPECT_DOUBLE_EQ(s.planner.connectorPiece, defaults.connectorPiece);
  EXPECT_EQ(s.planner.allowDirect, defaults.allowDirect);
  EXPECT_DOUBLE_EQ(s.planner.apf.xi, defaults.apf.xi);
  EXPECT_DOUBLE_EQ(s.planner.apf.eta, defaults.apf.eta);
  EXPECT_DOUBLE_EQ(s.planner.apf.rho0, defaults.apf.rho0);
  EXPECT_DOUBLE_EQ(s.planner.apf.n, defaults.apf.n);
  EXPECT_DOUBLE_EQ(s.planner.apf.step, defaults.apf.step);
  EXPECT_DOUBLE_EQ(s.planner.apf.goalTolerance, defaults.apf.goalTolerance);
  EXPECT_EQ(s.planner.apf.maxSteps, defaults.apf.maxSteps);
  EXPECT_EQ(s.planner.apf.stallWindow, defaults.apf.stallWindow);
  EXPECT_DOUBLE_EQ(s.planner.apf.maxTurn, kPi / 3 * defaults.apf.step);
  EXPECT_TRUE(s.events.empty());
  EXPECT_DOUBLE_EQ(s.sim.dt, sim.dt);
  EXPECT_DOUBLE_EQ(s.sim.timeLimit, sim.timeLimit);
  EXPECT_EQ(s.sim.order, TargetOrder::Scenario);
  EXPECT_EQ(s.render.width, render.width);
  EXPECT_EQ(s.render.height, render.height);
  EXPECT_EQ(s.render.title, "");
}

TEST(Scenario, HeadingsAreWrappedAndMeasuredCounterClockwiseFromX) {
  const Scenario s = parseScenario(patched(R"({"uav": {"heading_deg": 270},
      "targets": [{"id": "T1", "position_km": [900, 900],
                   "moves": [{"at_s": 1, "direction_deg": 180, "distance_km": 100}]}]})"),
                                   "x.json");
  EXPECT_DOUBLE_EQ(s.uav.headingRad, -kPi / 2);
  EXPECT_DOUBLE_EQ(s.targets[0].moves[0].directionRad, kPi);
}

TEST(Scenario, UnknownKeyNamesItsPathAndSuggestsTheKnownOne) {
  const auto problems = problemsOf(patched(R"({"threats": {"radars": [
      {"id": "R1", "position_km": [500, 500], "kill_radius_km": 100},
      {"id": "R2", "position_km": [600, 100], "kill_radius_km": 10},
      {"id": "R3", "position_km": [100, 600], "kil_radius_km": 10}]}})"));
  EXPECT_PROBLEM(problems,
                 "x.json: threats.radars[2].kil_radius_km: unknown key (did you mean "
                 "\"kill_radius_km\"?)");
  // And the real key is then missing.
  EXPECT_PROBLEM(problems, "x.json: threats.radars[2].kill_radius_km: required key is missing");
}

TEST(Scenario, UnknownKeyWithoutNearMatchListsTheKnownKeys) {
  const auto problems = problemsOf(patched(R"({"weather": "rain", "sim": {"zzz": 1}})"));
  EXPECT_PROBLEM(problems, "x.json: weather: unknown key (expected one of \"name\"");
  EXPECT_PROBLEM(problems,
                 "x.json: sim.zzz: unknown key (expected one of \"dt_s\", "
                 "\"time_limit_s\", \"target_order\")");
}

TEST(Scenario, MissingUnitSuffixIsSuggested) {
  const auto problems = problemsOf(patched(R"({"planner": {"apf": {"rho0": 100}}})"));
  EXPECT_PROBLEM(problems, "planner.apf.rho0: unknown key (did you mean \"rho0_km\"?)");
}

TEST(Scenario, KOutOfRangeNamesPlannerK) {
  const auto problems = problemsOf(patched(R"({"planner": {"k": 2}})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0], "x.json: planner.k: 2 is out of range, expected a number in [0, 1]");
}

TEST(Scenario, RangesOfOtherFields) {
  const auto problems = problemsOf(patched(R"({
      "uav": {"speed_km_s": 0, "max_turn_deg_per_km": 181, "hit_radius_km": -1,
              "sensing_range_km": 0},
      "planner": {"radar_gain_km4": -1, "connector_candidates": 0,
                  "apf": {"xi": 0, "eta": -0.5, "step_km": 0, "max_steps": 0}},
      "sim": {"dt_s": 0, "time_limit_s": -5},
      "render": {"width_px": 8193, "height_px": 15}})"));
  EXPECT_PROBLEM(problems, "uav.speed_km_s: 0 is out of range, expected a number > 0");
  EXPECT_PROBLEM(problems,
                 "uav.max_turn_deg_per_km: 181 is out of range, expected a number in (0, 180]");
  EXPECT_PROBLEM(problems, "uav.hit_radius_km: -1 is out of range");
  EXPECT_PROBLEM(problems, "uav.sensing_range_km: 0 is out of range");
  EXPECT_PROBLEM(problems, "planner.radar_gain_km4: -1 is out of range, expected a number >= 0");
  EXPECT_PROBLEM(problems,
                 "planner.connector_candidates: 0 is out of range, expected an integer in [1, 64]");
  EXPECT_PROBLEM(problems, "planner.apf.xi: 0 is out of range");
  EXPECT_PROBLEM(problems, "planner.apf.eta: -0.5 is out of range");
  EXPECT_PROBLEM(problems, "planner.apf.step_km: 0 is out of range");
  EXPECT_PROBLEM(problems, "planner.apf.max_steps: 0 is out of range");
  EXPECT_PROBLEM(problems, "sim.dt_s: 0 is out of range");
  EXPECT_PROBLEM(problems, "sim.time_limit_s: -5 is out of range");
  EXPECT_PROBLEM(problems,
                 "render.width_px: 8193 is out of range, expected an integer in [16, 8192]");
  EXPECT_PROBLEM(problems, "render.height_px: 15 is out of range");
  EXPECT_EQ(problems.size(), 14u) << joined(problems);
}

TEST(Scenario, IntegersMayBeWrittenAsWholeFloatsButNotFractions) {
  const Scenario s =
      parseScenario(patched(R"({"planner": {"apf": {"max_steps": 2e4}}})"), "x.json");
  EXPECT_EQ(s.planner.apf.maxSteps, 20000u);
  const auto problems = problemsOf(patched(R"({"planner": {"connector_candidates": 2.5}})"));
  EXPECT_PROBLEM(
      problems,
      "planner.connector_candidates: 2.5 is not an integer, expected an integer in [1, 64]");
}

TEST(Scenario, SeveralProblemsAreAllReported) {
  const auto problems = problemsOf(patched(R"({
      "name": "",
      "uav": {"speed_km_s": -1},
      "planner": {"k": 2, "allow_direct": "yes"},
      "sim": {"target_order": "random"}})"));
  EXPECT_PROBLEM(problems, "x.json: name: is empty, expected a non-empty string");
  EXPECT_PROBLEM(problems, "x.json: uav.speed_km_s: -1 is out of range");
  EXPECT_PROBLEM(problems, "x.json: planner.k: 2 is out of range");
  EXPECT_PROBLEM(problems,
                 "x.json: planner.allow_direct: expected true or false, got a string (\"yes\")");
  EXPECT_PROBLEM(problems,
                 "x.json: sim.target_order: \"random\" is not allowed, expected one of "
                 "\"scenario\", \"least_cost\"");
  EXPECT_EQ(problems.size(), 5u) << joined(problems);

  // what() carries all of them, one per line.
  try {
    parseScenario(patched(R"({"name": "", "planner": {"k": 2}})"), "x.json");
    FAIL() << "accepted";
  } catch (const uav::io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), e.problems()[0] + "\n" + e.problems()[1]);
  }
}

TEST(Scenario, MissingRequiredFields) {
  auto problems = problemsOf(patched(R"({"name": null, "uav": {"speed_km_s": null}})"));
  EXPECT_PROBLEM(problems, "x.json: name: required key is missing, expected a non-empty string");
  EXPECT_PROBLEM(problems,
                 "x.json: uav.speed_km_s: required key is missing, expected a number > 0");
  EXPECT_EQ(problems.size(), 2u) << joined(problems);

  problems = problemsOf(patched(R"({"battlefield": null, "targets": null})"));
  EXPECT_PROBLEM(problems, "x.json: battlefield: required key is missing, expected an object");
  EXPECT_PROBLEM(problems, "x.json: targets: required key is missing");

  problems = problemsOf(patched(R"({"targets": []})"));
  EXPECT_PROBLEM(problems, "x.json: targets: is empty, expected at least one target");
}

TEST(Scenario, WrongTypes) {
  const auto problems = problemsOf(patched(R"({
      "name": 7,
      "uav": {"speed_km_s": "fast"},
      "threats": {"radars": {"id": "R1"}},
      "sim": "fast"})"));
  EXPECT_PROBLEM(problems, "x.json: name: expected a non-empty string, got the number 7");
  EXPECT_PROBLEM(problems,
                 "x.json: uav.speed_km_s: expected a number > 0, got a string (\"fast\")");
  EXPECT_PROBLEM(problems, "x.json: threats.radars: expected an array of radars, got an object");
  EXPECT_PROBLEM(problems, "x.json: sim: expected an object, got a string (\"fast\")");
  EXPECT_EQ(problems.size(), 4u) << joined(problems);
}

TEST(Scenario, TopLevelMustBeAnObject) {
  const auto problems = problemsOf("[1, 2]");
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0], "x.json: (root): expected an object, got an array of 2 elements");
}

TEST(Scenario, BadPointArrays) {
  const auto problems = problemsOf(patched(R"({
      "uav": {"start_km": [1, 2, 3]},
      "targets": [{"id": "T1", "position_km": ["a", 5]},
                  {"id": "T2", "position_km": 5}]})"));
  EXPECT_PROBLEM(problems,
                 "x.json: uav.start_km: expected a point [x, y] in km, got an array of 3 elements");
  EXPECT_PROBLEM(problems,
                 "x.json: targets[0].position_km[0]: expected a number, got a string (\"a\")");
  EXPECT_PROBLEM(problems,
                 "x.json: targets[1].position_km: expected a point [x, y] in km, got the number 5");
  EXPECT_EQ(problems.size(), 3u) << joined(problems);
}

TEST(Scenario, BattlefieldMaxMustExceedMin) {
  const auto problems =
      problemsOf(patched(R"({"battlefield": {"min_km": [0, 0], "max_km": [1000, 0]}})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);  // no echo of "outside the battlefield"
  EXPECT_EQ(problems[0],
            "x.json: battlefield: max_km (1000, 0) must exceed min_km (0, 0) on both axes");
}

TEST(Scenario, JsonSyntaxErrorNamesLineAndColumn) {
  const auto problems = problemsOf(R"({
  "name": "x",
  "battlefield": {"min_km": [0, 0],, "max_km": [1, 1]}
})");
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  // The second comma of line 3 is its 36th character.
  EXPECT_EQ(problems[0].rfind("x.json:3:36: invalid JSON: ", 0), 0u) << problems[0];
}

TEST(Scenario, JsonSyntaxErrorAtEndOfInput) {
  const auto problems = problemsOf("{\n  \"name\": \"x\",\n");
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0].rfind("x.json:3:1: invalid JSON: ", 0), 0u) << problems[0];
  EXPECT_NE(problems[0].find("end of input"), std::string::npos) << problems[0];
}

TEST(Scenario, NumberTooLargeIsPlaced) {
  const auto problems = problemsOf("{\n  \"name\": 1e999\n}");
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0].rfind("x.json:2:11: invalid JSON: ", 0), 0u) << problems[0];
}

TEST(Scenario, DuplicateJsonKeysAreReported) {
  const auto problems = problemsOf(R"({
  "name": "a",
  "battlefield": {"min_km": [0, 0], "max_km": [1000, 1000]},
  "uav": {"start_km": [0, 0], "speed_km_s": 0.25, "max_turn_deg_per_km": 60, "hit_radius_km": 2},
  "targets": [{"id": "T1", "position_km": [900, 900]},
              {"id": "T2", "position_km": [800, 800], "position_km": [700, 700]}],
  "name": "b"
})");
  EXPECT_PROBLEM(problems, "x.json: targets[1].position_km: duplicate key");
  EXPECT_PROBLEM(problems, "x.json: name: duplicate key");
  EXPECT_EQ(problems.size(), 2u) << joined(problems);
}

TEST(Scenario, MoveWithBothToAndDirection) {
  const auto problems = problemsOf(patched(R"({"targets": [{"id": "T1", "position_km": [900, 900],
      "moves": [{"at_s": 10, "to_km": [800, 800], "direction_deg": 90, "distance_km": 10}]}]})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_PROBLEM(problems,
                 "x.json: targets[0].moves[0]: gives both \"to_km\" and "
                 "\"direction_deg\"/\"distance_km\"");
}

TEST(Scenario, MoveWithNeitherOrHalfADirection) {
  const auto problems = problemsOf(patched(R"({"targets": [{"id": "T1", "position_km": [900, 900],
      "moves": [{"at_s": 10}, {"at_s": 20, "direction_deg": 90}]}]})"));
  EXPECT_PROBLEM(problems, "x.json: targets[0].moves[0]: says nowhere to go");
  EXPECT_PROBLEM(problems, "x.json: targets[0].moves[1].distance_km: required key is missing");
  EXPECT_EQ(problems.size(), 2u) << joined(problems);
}

TEST(Scenario, UnsortedMoves) {
  const auto problems = problemsOf(patched(R"({"targets": [{"id": "T1", "position_km": [900, 900],
      "moves": [{"at_s": 2000, "to_km": [800, 800]}, {"at_s": 2000, "to_km": [700, 800]},
                {"at_s": 1000, "to_km": [600, 800]}]}]})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0],
            "x.json: targets[0].moves[2].at_s: 1000 is earlier than the previous "
            "move's 2000, expected moves sorted by at_s, ascending");
}

TEST(Scenario, DuplicateIds) {
  const auto problems = problemsOf(patched(R"({
      "threats": {"radars": [{"id": "R1", "position_km": [500, 500], "kill_radius_km": 100},
                             {"id": "X", "position_km": [100, 500], "kill_radius_km": 10}],
                  "sams": [{"id": "R1", "position_km": [200, 800], "relative_height_km": 5},
                           {"id": "", "position_km": [300, 800], "relative_height_km": 5}]},
      "targets": [{"id": "T1", "position_km": [900, 900]}, {"id": "T1", "position_km": [800, 900]}]})"));
  EXPECT_PROBLEM(problems,
                 "x.json: threats.sams[0].id: \"R1\" is already the id of threats.radars[0]");
  EXPECT_PROBLEM(problems, "x.json: threats.sams[1].id: is empty, expected a non-empty string");
  EXPECT_PROBLEM(problems, "x.json: targets[1].id: \"T1\" is already the id of targets[0]");
  EXPECT_EQ(problems.size(), 3u) << joined(problems);
}

TEST(Scenario, RemoveThreatMustNameAThreatPresentAtItsTime) {
  auto problems =
      problemsOf(patched(R"({"events": [{"at_s": 10, "type": "remove_threat", "id": "R9"}]})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_PROBLEM(problems, "x.json: events[0].id: no threat \"R9\" exists at 10 s");

  // Added later in time than the removal (though earlier in the file): still unknown then.
  problems = problemsOf(patched(R"({"events": [
      {"at_s": 10, "type": "add_radar", "radar": {"id": "R9", "position_km": [100, 900], "kill_radius_km": 5}},
      {"at_s": 5, "type": "remove_threat", "id": "R9"},
      {"at_s": 20, "type": "remove_threat", "id": "S1"},
      {"at_s": 30, "type": "remove_threat", "id": "S1"}]})"));
  EXPECT_PROBLEM(problems, "x.json: events[1].id: no threat \"R9\" exists at 5 s");
  EXPECT_PROBLEM(problems, "x.json: events[3].id: no threat \"S1\" exists at 30 s");
  EXPECT_EQ(problems.size(), 2u) << joined(problems);

  // Removing an added one is fine.
  const Scenario s = parseScenario(patched(R"({"events": [
      {"at_s": 10, "type": "add_radar", "radar": {"id": "R9", "position_km": [100, 900], "kill_radius_km": 5}},
      {"at_s": 20, "type": "remove_threat", "id": "R9"}]})"),
                                   "x.json");
  EXPECT_EQ(s.events.size(), 2u);
}

TEST(Scenario, AddedThreatIdsMustNotCollide) {
  const auto problems = problemsOf(patched(R"({"events": [
      {"at_s": 10, "type": "add_sam", "sam": {"id": "R1", "position_km": [100, 900], "relative_height_km": 1}}]})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0],
            "x.json: events[0].sam.id: \"R1\" is already in use at 10 s (by "
            "threats.radars[0]), expected a new threat id");
}

TEST(Scenario, EventsAreSortedStablyByTime) {
  const Scenario s = parseScenario(patched(R"({"events": [
      {"at_s": 100, "type": "set_k", "k": 0.1},
      {"at_s": 100, "type": "set_k", "k": 0.2},
      {"at_s": 50, "type": "set_k", "k": 0.3}]})"),
                                   "x.json");
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_DOUBLE_EQ(s.events[0].k, 0.3);
  EXPECT_DOUBLE_EQ(s.events[1].k, 0.1);
  EXPECT_DOUBLE_EQ(s.events[2].k, 0.2);
}

TEST(Scenario, EventProblems) {
  const auto problems = problemsOf(patched(R"({"events": [
      {"at_s": -1, "type": "set_k", "k": 1.5},
      {"at_s": 1, "type": "add_radr", "radar": {}},
      {"at_s": 2, "type": "add_radar", "k": 0.5},
      {"at_s": 3, "type": "add_radar", "radar": {"id": "R5", "position_km": [1, 1], "kill_radius_km": 1, "gain": 3}}]})"));
  EXPECT_PROBLEM(problems, "x.json: events[0].at_s: -1 is out of range, expected a number >= 0");
  EXPECT_PROBLEM(problems, "x.json: events[0].k: 1.5 is out of range");
  EXPECT_PROBLEM(problems, "x.json: events[1].type: \"add_radr\" is not allowed",
                 "(did you mean \"add_radar\"?)");
  EXPECT_PROBLEM(problems, "x.json: events[2].radar: required key is missing");
  EXPECT_PROBLEM(problems, "x.json: events[2].k: unknown key");
  EXPECT_PROBLEM(problems,
                 "x.json: events[3].radar.gain: unknown key (did you mean \"gain_km4\"?)");
  EXPECT_EQ(problems.size(), 6u) << joined(problems);
}

TEST(Scenario, PositionsOutsideTheBattlefield) {
  const auto problems = problemsOf(patched(R"({
      "uav": {"start_km": [-1, 0]},
      "threats": {"radars": [{"id": "R1", "position_km": [500, 1001], "kill_radius_km": 100}]},
      "targets": [{"id": "T1", "position_km": [900, 900],
                   "moves": [{"at_s": 10, "to_km": [950, 200]},
                             {"at_s": 20, "direction_deg": 0, "distance_km": 100},
                             {"at_s": 30, "to_km": [900, 900]}]}],
      "events": [{"at_s": 5, "type": "add_sam", "sam": {"id": "S9", "position_km": [2000, 0], "relative_height_km": 1}}]})"));
  EXPECT_PROBLEM(
      problems,
      "x.json: uav.start_km: (-1, 0) lies outside the battlefield [0, 1000] x [0, 1000] km");
  EXPECT_PROBLEM(problems,
                 "x.json: threats.radars[0].position_km: (500, 1001) lies outside the battlefield");
  EXPECT_PROBLEM(
      problems,
      "x.json: targets[0].moves[1]: destination (1050, 200) lies outside the battlefield");
  EXPECT_PROBLEM(problems,
                 "x.json: events[0].sam.position_km: (2000, 0) lies outside the battlefield");
  EXPECT_EQ(problems.size(), 4u) << joined(problems);
}

TEST(Scenario, StartInsideAKillZone) {
  const auto problems = problemsOf(patched(R"({"uav": {"start_km": [450, 450]}})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_PROBLEM(problems,
                 "x.json: uav.start_km: the UAV starts inside the kill zone of radar \"R1\"");
}

TEST(Scenario, TargetInsideAKillZoneNamesBothIds) {
  const auto problems =
      problemsOf(patched(R"({"targets": [{"id": "T7", "position_km": [560, 500]}]})"));
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_EQ(problems[0],
            "x.json: targets[0].position_km: target \"T7\" starts inside the kill "
            "zone of radar \"R1\" (60 km from it, kill radius 100 km)");
}

TEST(Scenario, OnTheKillZoneBorderIsAllowed) {
  EXPECT_NO_THROW(parseScenario(
      patched(R"({"targets": [{"id": "T1", "position_km": [600, 500]}]})"), "x.json"));
}

TEST(Scenario, UnreadableFileNamesTheFile) {
  const std::string path = "/nonexistent-dir/missing-scenario.json";
  try {
    loadScenario(path);
    FAIL() << "loaded a missing file";
  } catch (const uav::io::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].rfind(path + ": cannot read the file", 0), 0u) << e.problems()[0];
  }
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    loadScenario(dir);
    FAIL() << "loaded a directory";
  } catch (const uav::io::InputError& e) {
    EXPECT_EQ(e.problems().at(0).rfind(dir + ": cannot read the file", 0), 0u) << e.problems()[0];
  }
}

TEST(Scenario, LoadsFromAFileAndNamesItInMessages) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("uavsim_scenario_test_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path);
    out << kMinimal;
  }
  const Scenario s = loadScenario(path.string());
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.sourcePath, path.string());
  {
    std::ofstream out(path);
    out << patched(R"({"planner": {"k": 2}})");
  }
  try {
    loadScenario(path.string());
    ADD_FAILURE() << "accepted k = 2";
  } catch (const uav::io::InputError& e) {
    EXPECT_EQ(e.problems().at(0),
              path.string() + ": planner.k: 2 is out of range, expected a number in [0, 1]");
  }
  std::filesystem::remove(path);
}

TEST(Scenario, ShippedScenariosLoad) {
  // Tests run from the project root.
  for (const auto& entry : std::filesystem::directory_iterator("scenarios")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW({
      try {
        loadScenario(entry.path().string());
      } catch (const uav::io::InputError& e) {
        ADD_FAILURE() << e.what();
        throw;
      }
    });
  }
}

TEST(Scenario, MessagesAreDeterministic) {
  const std::string text = patched(R"({"zeta": 1, "alpha": 2, "planner": {"k": 5, "q": 1}})");
  EXPECT_EQ(problemsOf(text), problemsOf(text));
}

}  // namespace
}  // namespace uav::sim

namespace uav::sim {
namespace {

// Work bounds: values that would make a run overflow or take hours are errors, not hangs.
TEST(ScenarioBounds, RejectsValuesThatWouldHangTheRun) {
  const std::string base =
      R"({"name": "b", "battlefield": {"min_km": [0, 0], "max_km": [BFMAX, 1000]},
    "uav": {"start_km": [10, 10], "speed_km_s": 0.25, "max_turn_deg_per_km": 60, "hit_radius_km": 2},
    "targets": [{"id": "T1", "position_km": [900, 900]}], "sim": {"dt_s": DT, "time_limit_s": 1e5},
    "planner": {"apf": {"max_steps": STEPS}}})";
  auto make = [&](std::string bf, std::string dt, std::string steps) {
    std::string s = base;
    s.replace(s.find("BFMAX"), 5, bf);
    s.replace(s.find("DT"), 2, dt);
    s.replace(s.find("STEPS"), 5, steps);
    return s;
  };
  EXPECT_NO_THROW(parseScenario(make("1000", "4", "20000"), "ok.json"));
  auto problemOf = [&](const std::string& text) -> std::string {
    try {
      parseScenario(text, "b.json");
    } catch (const uav::io::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(problemOf(make("1e9", "4", "20000")).find("b.json: battlefield: coordinates beyond"),
            std::string::npos);
  EXPECT_NE(problemOf(make("1000", "0.001", "20000")).find("b.json: sim: time_limit_s / dt_s"),
            std::string::npos);
  EXPECT_NE(problemOf(make("1000", "4", "1e9")).find("planner.apf.max_steps"), std::string::npos);
}

}  // namespace
}  // namespace uav::sim
