#pragma once
/// The method registry: one row per planning method, read by everything that lists, parses,
/// checks, runs or draws methods (the planner's seam, the scenario reader, the command line,
/// the comparison and its figure, the Python module, `uavsim methods` and docs/planner.md).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "planner/geometry.h"
#include "planner/method.h"
#include "planner/plan.h"

namespace uav::planner {

class Planner;
struct PlannerParams;

/// How the comparison figure draws a method's path: told apart by colour, width and pattern,
/// so that it reads in grey print too. Colours from a colour-blind-safe set (Okabe and Ito),
/// far from the mission figure's green and red.
struct FigureStyle {
  enum class Line { Solid, Dashed, Dotted };
  uint32_t rgb = 0x000000;  ///< 0xRRGGBB
  float widthPx = 1.5f;     ///< of a 1024-pixel figure
  Line line = Line::Solid;
  bool drawnLast = false;  ///< on top of the others (the path a reader compares them with)
};

/// A method's settings that cannot be used: the scenario key and why.
struct SettingsProblem {
  std::string key;  ///< e.g. "planner.grid.cell_km"
  std::string why;
};

struct MethodEntry {
  std::string_view name;         ///< Method's name: lower case, no spaces
  std::string_view description;  ///< one line: `uavsim methods`, --help, docs/planner.md
  std::string_view settingsKey;  ///< the scenario object of its settings, or "" (none)
  /// The method itself. Planner::plan sets the plan's method, k, timing and yardstick around
  /// it; the function fills in the rest (status, parts, path, cost).
  Plan (*plan)(const Planner& planner, const PlanRequest& request) = nullptr;
  FigureStyle figure;
  /// Why its settings in `params` cannot be used on `battlefield`; null: they always can.
  std::optional<SettingsProblem> (*settingsProblem)(const PlannerParams& params,
                                                    const Rect& battlefield) = nullptr;
};

/// Every row, in the order of Method::all(); methods/registry.cpp holds the table.
std::span<const MethodEntry> methodRegistry();

/// Why `method`'s settings in `params` cannot be used on `battlefield`, or nullopt.
std::optional<SettingsProblem> methodSettingsProblem(Method method, const PlannerParams& params,
                                                     const Rect& battlefield);

}  // namespace uav::planner
