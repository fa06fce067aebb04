// The paper's method stays exactly as it was: every plan of scenarios/ at k = 0, 0.5 and 1, and
// every run, against the reference recorded from the program before the other methods were
// added (tests/golden/paper/reference.json). Numbers are compared exactly: the method's results
// are bit-deterministic, and any change to them is a change of the paper's method.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "planner/planner.h"
#include "scenario/scenario.h"
#include "sim/world.h"

namespace uav::planner {
namespace {

nlohmann::json reference() {
  std::ifstream in("tests/golden/paper/reference.json");
  return nlohmann::json::parse(in);
}

TEST(PaperReference, EveryPlanOfTheScenariosIsAsBefore) {
  const nlohmann::json ref = reference();
  ASSERT_EQ(ref["plans"].size(), 18u);
  for (const auto& r : ref["plans"]) {
    const std::string name = r["scenario"];
    const int target = r["target"];
    const double k = r["k"];
    SCOPED_TRACE(name + " T" + std::to_string(target) + " k " + std::to_string(k));
    sim::Scenario sc = sim::loadScenario("scenarios/" + name + ".json");
    ASSERT_EQ(sc.planner.method, Method::Paper);
    sc.planner.k = k;
    const Planner planner(sc.threats, sc.planner);
    const Plan plan =
        planner.plan({sc.uav.start, sc.targets.at(target - 1).position, sc.uav.headingRad});
    EXPECT_EQ(std::string(toString(plan.status)), r["status"].get<std::string>());
    if (!plan.found()) continue;
    EXPECT_EQ(plan.cost.fuel, r["cost"]["fuel"].get<double>());
    EXPECT_EQ(plan.cost.radar, r["cost"]["radar"].get<double>());
    EXPECT_EQ(plan.cost.sam, r["cost"]["sam"].get<double>());
    EXPECT_EQ(plan.total, r["cost"]["total"].get<double>());
    EXPECT_EQ(plan.minRadarMargin, r["min_radar_margin_km"].get<double>());
    ASSERT_EQ(plan.path.size(), r["path_points"].get<size_t>());
    double sx = 0.0, sy = 0.0;  // summed in order, as the reference was
    for (const Vec2& p : plan.path) {
      sx += p.x();
      sy += p.y();
    }
    EXPECT_EQ(sx, r["path_sum_km"][0].get<double>());
    EXPECT_EQ(sy, r["path_sum_km"][1].get<double>());
    const auto& samples = r["path_samples_km"];
    for (size_t i = 0; i < samples.size(); ++i) {
      const size_t at = static_cast<size_t>(std::lround(i * (plan.path.size() - 1) / 9.0));
      EXPECT_EQ(plan.path[at].x(), samples[i][0].get<double>()) << "sample " << i;
      EXPECT_EQ(plan.path[at].y(), samples[i][1].get<double>()) << "sample " << i;
    }
  }
}

TEST(PaperReference, EveryRunOfTheScenariosIsAsBefore) {
  const nlohmann::json ref = reference();
  ASSERT_EQ(ref["runs"].size(), 4u);
  for (const auto& r : ref["runs"]) {
    const std::string name = r["scenario"];
    SCOPED_TRACE(name);
    sim::World world(sim::loadScenario("scenarios/" + name + ".json"));
    world.run();
    EXPECT_EQ(std::string(sim::toString(world.outcome())), r["outcome"].get<std::string>());
    EXPECT_EQ(world.time(), r["sim_time_s"].get<double>());
    EXPECT_EQ(world.steps(), r["steps"].get<size_t>());
    EXPECT_EQ(world.distanceFlown(), r["track_length_km"].get<double>());
    EXPECT_EQ(world.flownCost().radar + world.flownCost().sam,
              r["track_threat_cost"].get<double>());
    EXPECT_EQ(std::to_string(world.stateHash()), r["final_state_hash"].get<std::string>());
    EXPECT_EQ(world.recording().replans.size(), r["replans"].get<size_t>());
  }
}

}  // namespace
}  // namespace uav::planner
