#pragma once
/// The planning methods behind one seam (Planner::plan): which one answers is configuration.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uav::planner {

enum class Method {
  Paper,    ///< the paper's method: APF connectors + Dijkstra over the Voronoi roadmap
  Refined,  ///< least J: corridor search over the power diagram, then continuous optimisation
  Grid,     ///< A* on an 8-connected grid (the comparison's baseline)
  RrtStar,  ///< OMPL's RRT* with a seeded RNG and an iteration budget (deterministic)
};

/// "paper", "refined", "grid", "rrtstar": the names in scenario files and on the command line.
std::string_view toString(Method m);
/// The method of that name, or nullopt.
std::optional<Method> parseMethod(std::string_view name);
/// Every method name, in enum order.
const std::vector<std::string>& methodNames();

}  // namespace uav::planner
