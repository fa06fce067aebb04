#include "planner/method.h"

namespace uav::planner {

std::string_view toString(Method m) {
  switch (m) {
    case Method::Paper:
      return "paper";
    case Method::Refined:
      return "refined";
    case Method::Grid:
      return "grid";
    case Method::RrtStar:
      return "rrtstar";
  }
  return "unknown";
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = {"paper", "refined", "grid", "rrtstar"};
  return names;
}

std::optional<Method> parseMethod(std::string_view name) {
  for (Method m : {Method::Paper, Method::Refined, Method::Grid, Method::RrtStar})
    if (toString(m) == name) return m;
  return std::nullopt;
}

}  // namespace uav::planner
