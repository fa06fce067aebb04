// Geometry answers at the edges of what a scenario may say (docs/errors.md, "Geometry answers"):
// a radar of kill radius 0, a field at the coordinate limit, a grid cell the method never reads,
// a turn limit too low for the target, a step longer than the run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "planner/fine_cost.h"
#include "planner/grid_cells.h"
#include "sim/world.h"

namespace uav::sim {
namespace {

using nlohmann::json;

// A small field: one radar between the start and the target, one SAM site off the line.
json smallField() {
  return json::parse(R"({
    "name": "edges",
    "battlefield": {"min_km": [0, 0], "max_km": [600, 400]},
    "uav": {"start_km": [50, 200], "heading_deg": 0, "speed_km_s": 0.25,
            "max_turn_deg_per_km": 60, "hit_radius_km": 2},
    "planner": {"k": 0.5, "radar_gain_km4": 1e8},
    "sim": {"dt_s": 4, "time_limit_s": 20000},
    "threats": {
      "radars": [{"id": "R1", "position_km": [300, 210], "kill_radius_km": 40}],
      "sams": [{"id": "S1", "position_km": [300, 60], "relative_height_km": 5, "range_km": 60}]
    },
    "targets": [{"id": "T1", "position_km": [550, 200]}]
  })");
}

Scenario parse(const json& j) {
  return parseScenario(j.dump(), "edges.json");
}

// The problems of a scenario that must be refused, as one string (empty when it loads).
std::string problemsOf(const json& j) {
  try {
    parse(j);
  } catch (const uav::io::InputError& e) {
    std::string all;
    for (const std::string& p : e.problems()) all += p + "\n";
    return all;
  }
  return "";
}

World runToEnd(const Scenario& sc) {
  World w(sc);
  w.run();
  return w;
}

bool inside(const planner::Rect& r, const Vec2& p) {
  return p.x() >= r.min.x() && p.x() <= r.max.x() && p.y() >= r.min.y() && p.y() <= r.max.y();
}

// --- a radar of kill radius 0 has no kill zone --------------------------------------------

TEST(GeometryAnswers, AZeroRadiusRadarOnTheStartIsFlownPastNotAnEnclosure) {
  json j = smallField();
  j["threats"]["radars"].push_back(
      {{"id", "R0"}, {"position_km", {50, 200}}, {"kill_radius_km", 0}});
  const World w = runToEnd(parse(j));
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  ASSERT_FALSE(w.recording().replans.empty());
  EXPECT_TRUE(w.recording().replans.front().plan.found())
      << w.recording().replans.front().plan.reason;
}

TEST(GeometryAnswers, AZeroRadiusRadarOnTheTargetIsFlownOver) {
  json j = smallField();
  j["threats"]["radars"].push_back(
      {{"id", "R0"}, {"position_km", {550, 200}}, {"kill_radius_km", 0}});
  const World w = runToEnd(parse(j));
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
}

TEST(GeometryAnswers, AZeroRadiusRadarPoppingUpOnTheUavAtTimeZeroNeitherDestroysNorEncloses) {
  json j = smallField();
  j["events"] =
      json::array({{{"at_s", 0},
                    {"type", "add_radar"},
                    {"radar", {{"id", "P0"}, {"position_km", {50, 200}}, {"kill_radius_km", 0}}}}});
  const World w = runToEnd(parse(j));
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  EXPECT_FALSE(w.recording().destroyed.has_value());
}

TEST(GeometryAnswers, AZeroRadiusRadarStillCostsItsThreatTerm) {
  // No kill zone, but the same 1/d^4 cost: a segment past it costs more than without it, and
  // its margin is R1's alone (50 km from R1's centre, kill radius 40).
  planner::ThreatField with = parse(smallField()).threats;
  const planner::ThreatField without = with;
  with.radars.push_back({"R0", {300, 270}, 0.0, 1e8});
  const Vec2 a{250, 260}, b{350, 260};
  EXPECT_DOUBLE_EQ(without.radarMargin(a, b), 10.0);
  EXPECT_DOUBLE_EQ(with.radarMargin(a, b), 10.0);
  EXPECT_DOUBLE_EQ(with.radarMargin(Vec2{300, 270}), 20.0);  // on R0 itself: R1's, 60 - 40
  const planner::CostParts c0 = planner::CostModel{without}.segment(a, b);
  const planner::CostParts c1 = planner::CostModel{with}.segment(a, b);
  EXPECT_FALSE(c1.lethal);
  EXPECT_GT(c1.radar, c0.radar);
}

// --- grid cells only for the grid method; the coordinate limit inclusive ------------------

TEST(GeometryAnswers, AFieldAtTheCoordinateLimitLoadsForThePaperMethod) {
  json j = smallField();
  j["battlefield"] = {{"min_km", {-1e6, -1e6}}, {"max_km", {1e6, 1e6}}};
  EXPECT_EQ(problemsOf(j), "");  // "within +-1e6 km", the limit included
  j["battlefield"]["max_km"] = {1.0000001e6, 1e6};
  EXPECT_NE(problemsOf(j).find("beyond +-1e6 km"), std::string::npos);
}

TEST(GeometryAnswers, AFieldWiderThan40000KmLoadsAndTheGridSizesItsCellsFromIt) {
  json j = smallField();
  j["battlefield"] = {{"min_km", {0, 0}}, {"max_km", {60000, 50000}}};
  EXPECT_EQ(problemsOf(j), "");
  j["planner"]["method"] = "grid";
  EXPECT_EQ(problemsOf(j), "");  // no cell_km: sized from the field
  const planner::Rect field{{0, 0}, {60000, 50000}};
  const double cell = planner::defaultGridCell(field);
  EXPECT_GT(cell, 20.0);
  EXPECT_EQ(planner::gridCellProblem(field, cell), "");
  EXPECT_NE(planner::gridCellProblem(field, cell - 0.01), "");  // the least that fits, to 1 cm
  EXPECT_EQ(planner::defaultGridCell(planner::Rect{{0, 0}, {1200, 1000}}), 20.0);
}

TEST(GeometryAnswers, AGridCellIsCheckedOnlyWhenTheGridMethodIsChosen) {
  json j = smallField();
  j["planner"]["grid"] = {{"cell_km", 0.001}};
  EXPECT_EQ(problemsOf(j), "");  // the paper method never reads it
  const Scenario paper = parse(j);
  EXPECT_THROW(checkMethodSettings(planner::Method::Grid, paper, "--method"), uav::io::InputError);
  EXPECT_NO_THROW(checkMethodSettings(planner::Method::Refined, paper, "--method"));
  j["planner"]["method"] = "grid";
  EXPECT_NE(
      problemsOf(j).find("edges.json: planner.grid.cell_km: 0.001 km cuts the battlefield into"),
      std::string::npos)
      << problemsOf(j);
}

TEST(GeometryAnswers, AGridMethodGivenAnUnusableCellAnswersWithoutAllocatingIt) {
  // A library caller bypassing the loader gets a reason, not 2.4e11 cells.
  Scenario sc = parse(smallField());
  sc.planner.method = planner::Method::Grid;
  sc.planner.grid.cellKm = 0.001;
  const planner::Planner planner(sc.threats, sc.planner);
  const planner::Plan p = planner.plan({sc.uav.start, sc.targets[0].position, 0.0});
  EXPECT_EQ(p.status, planner::PlanStatus::NoSafePath);
  EXPECT_NE(p.reason.find("planner.grid.cell_km"), std::string::npos) << p.reason;
}

// --- the step and the run ------------------------------------------------------------------

TEST(GeometryAnswers, AStepLongerThanTheRunIsRefusedNamingDtS) {
  json j = smallField();
  j["sim"] = {{"dt_s", 1e300}};
  EXPECT_NE(problemsOf(j).find("edges.json: sim.dt_s: 1e+300 s is longer than time_limit_s"),
            std::string::npos)
      << problemsOf(j);
  j["sim"] = {{"dt_s", 10}, {"time_limit_s", 10}};
  EXPECT_EQ(problemsOf(j), "");  // one step exactly as long as the run
}

// --- a turn limit too low for the target --------------------------------------------------

// The field of the issue's report: the paper method, a target to reach at 1 deg/km (a turn
// radius of 57.3 km) or 0.5 deg/km (114.6 km), in a field 400 km high.

class LowTurnLimit : public ::testing::TestWithParam<double> {};

TEST_P(LowTurnLimit, EndsInADefinedOutcomeAndTheTrackNeverLeavesTheBattlefield) {
  json j = smallField();
  j["uav"]["max_turn_deg_per_km"] = GetParam();
  j["uav"]["heading_deg"] = 90;  // the target lies behind its right shoulder: a sharp first turn
  const Scenario sc = parse(j);
  const World w = runToEnd(sc);
  EXPECT_TRUE(w.outcome() == Outcome::AllTargetsHit ||
              w.outcome() == Outcome::UnreachableWithTurnLimit)
      << toString(w.outcome()) << ": " << w.recording().outcomeReason;
  EXPECT_LT(w.time(), sc.sim.timeLimit);  // not circling until the time limit
  for (const TrackSample& s : w.recording().track)
    ASSERT_TRUE(inside(sc.threats.battlefield, s.position))
        << "(" << s.position.x() << ", " << s.position.y() << ") at t = " << s.time;
  EXPECT_LE(w.maxTurnPerKm(), sc.uav.maxTurnRad + 1e-12);
  if (w.outcome() == Outcome::UnreachableWithTurnLimit) {
    EXPECT_NE(w.recording().outcomeReason.find("it turns at most"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(DegreesPerKm, LowTurnLimit, ::testing::Values(1.0, 0.5, 0.3));

TEST(GeometryAnswers, ATargetInsideTheTurnCircleIsReachedByALoiterAndApproach) {
  // The target 20 km to the UAV's left at 1 deg/km: inside its 57 km turn circle. Pure pursuit
  // orbits it for ever; the loiter-and-approach flies on, turns back and hits it.
  json j = smallField();
  j["threats"]["radars"] = json::array();
  j["threats"]["sams"] = json::array();
  j["uav"]["start_km"] = {200, 150};
  j["uav"]["heading_deg"] = 0;
  j["uav"]["max_turn_deg_per_km"] = 1;
  j["targets"] = json::array({{{"id", "T1"}, {"position_km", {200, 170}}}});
  const World w = runToEnd(parse(j));
  EXPECT_EQ(w.outcome(), Outcome::AllTargetsHit) << w.recording().outcomeReason;
  bool told = false;
  for (const EventRecord& e : w.recording().events)
    told = told || e.description.find("loiter-and-approach") != std::string::npos;
  EXPECT_TRUE(told);
}

TEST(GeometryAnswers, ATurnCircleWiderThanTheFieldEndsUnreachableAtTheBorderNotBeyondIt) {
  // 0.1 deg/km: a turn radius of 573 km in a field 400 km high; the UAV heads for the top.
  json j = smallField();
  j["uav"]["max_turn_deg_per_km"] = 0.1;
  j["uav"]["heading_deg"] = 90;
  const Scenario sc = parse(j);
  const World w = runToEnd(sc);
  ASSERT_EQ(w.outcome(), Outcome::UnreachableWithTurnLimit) << w.recording().outcomeReason;
  EXPECT_TRUE(inside(sc.threats.battlefield, w.uav().position));
  EXPECT_NE(w.recording().outcomeReason.find("without leaving the battlefield"), std::string::npos)
      << w.recording().outcomeReason;
  EXPECT_NE(w.recording().outcomeReason.find("572.958 km"), std::string::npos)
      << w.recording().outcomeReason;
}

}  // namespace
}  // namespace uav::sim
