// The method registry (method_registry.h): the one table every list, parser, check and figure of
// methods reads.
#include "planner/method_registry.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "planner/fine_cost.h"
#include "planner/grid_cells.h"
#include "planner/planner.h"
#include "scenario/scenario.h"

namespace uav::planner {
namespace {

TEST(MethodRegistry, BuiltInsAreTheFirstRows) {
  // Code names these four (method.h); their rows must stay where the handles point.
  EXPECT_EQ(Method::Paper.name(), "paper");
  EXPECT_EQ(Method::Refined.name(), "refined");
  EXPECT_EQ(Method::Grid.name(), "grid");
  EXPECT_EQ(Method::RrtStar.name(), "rrtstar");
  EXPECT_TRUE(Method() == Method::Paper);  // the default is the paper's
}

TEST(MethodRegistry, EveryRowIsComplete) {
  std::set<std::string_view> names;
  std::set<uint32_t> colours;
  for (const MethodEntry& row : methodRegistry()) {
    SCOPED_TRACE(std::string(row.name));
    EXPECT_TRUE(names.insert(row.name).second) << "a name used twice";
    EXPECT_TRUE(colours.insert(row.figure.rgb).second) << "a colour used twice";
    for (char c : row.name) EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) << c;
    EXPECT_FALSE(row.description.empty());
    EXPECT_NE(row.plan, nullptr);
    EXPECT_TRUE(row.settingsKey.empty() || row.settingsKey.starts_with("planner."));
  }
  EXPECT_EQ(names.size(), methodNames().size());
}

TEST(MethodRegistry, NamesParseBackToTheirRows) {
  for (Method m : Method::all()) {
    const std::optional<Method> back = parseMethod(m.name());
    ASSERT_TRUE(back);
    EXPECT_TRUE(*back == m);
    EXPECT_EQ(&back->entry(), &m.entry());
  }
  EXPECT_FALSE(parseMethod("astar"));
  EXPECT_FALSE(parseMethod("Paper"));  // names are exact
  // The list the help texts and --methods' default show: every name, in registry order.
  std::vector<std::string> listed;
  std::stringstream commas(methodNameList(",", ","));
  for (std::string name; std::getline(commas, name, ',');) listed.push_back(name);
  EXPECT_EQ(listed, methodNames());
  EXPECT_TRUE(methodNameList().ends_with(" or " + methodNames().back()));
}

TEST(MethodRegistry, TheGridRowRefusesACellTooFineForTheField) {
  PlannerParams params;
  const Rect field{{0, 0}, {4000, 4000}};
  params.grid.cellKm = 0.5;  // 64e6 cells
  const auto problem = methodSettingsProblem(Method::Grid, params, field);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->key, "planner.grid.cell_km");
  EXPECT_EQ(problem->why, gridCellProblem(field, 0.5));
  // The other methods never read it; a grid sized from the field always fits.
  EXPECT_FALSE(methodSettingsProblem(Method::Paper, params, field));
  params.grid.cellKm = 0.0;
  EXPECT_FALSE(methodSettingsProblem(Method::Grid, params, field));
}

TEST(MethodRegistry, EachRowPlansThroughTheSeamAndNamesItself) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  PlannerParams params = sc.planner;
  params.rrtstar.iterations = 300;  // a budget, not logic: kept small
  const Planner planner(sc.threats, params);
  for (Method m : Method::all()) {
    SCOPED_TRACE(std::string(m.name()));
    const Plan plan = planner.plan(m, {sc.uav.start, sc.targets[1].position, sc.uav.headingRad});
    EXPECT_TRUE(plan.method == m);
    EXPECT_EQ(plan.k, params.k);
    EXPECT_GE(plan.planningMs, 0.0);
    EXPECT_FALSE(plan.costFine) << "the yardstick only when asked for";
  }
}

TEST(MethodRegistry, TheYardstickIsTheFineCostOfThePlan) {
  const sim::Scenario sc = sim::loadScenario("scenarios/paper-fig4.json");
  const Planner planner(sc.threats, sc.planner);
  const PlanRequest bare{sc.uav.start, sc.targets[0].position, sc.uav.headingRad};
  PlanRequest measured = bare;
  measured.yardstick = true;
  Plan plain = planner.plan(bare);
  const Plan withYardstick = planner.plan(measured);
  ASSERT_TRUE(withYardstick.found() && withYardstick.costFine);
  addFineCost(planner.costModel(), planner.costPieceLength(), plain);
  EXPECT_EQ(withYardstick.path, plain.path);
  EXPECT_EQ(withYardstick.costFine->weighted(0.5), plain.costFine->weighted(0.5));
  for (size_t i = 0; i < plain.parts.size(); ++i)
    EXPECT_EQ(withYardstick.parts[i].costFine->fuel, plain.parts[i].costFine->fuel);
}

}  // namespace
}  // namespace uav::planner
