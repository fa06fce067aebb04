#pragma once
/// How finely the grid method may cut a battlefield: public, so that the scenario loader and the
/// command line refuse a cell the grid method could not use before it plans.
#include <string>

#include "planner/geometry.h"

namespace uav::planner {

/// The most cells the grid method cuts a battlefield into (memory and time stay bounded).
constexpr double kMaxGridCells = 4.0e6;
/// The cell size of a grid method left to size itself: 20 km, or coarser on a field so large
/// that 20 km cells would be more than kMaxGridCells (rounded up to a metre).
double defaultGridCell(const Rect& battlefield);
/// Why cells of `cellKm` cannot cut `battlefield` (more than kMaxGridCells of them, with the
/// least size that fits), or "" when they can.
std::string gridCellProblem(const Rect& battlefield, double cellKm);

}  // namespace uav::planner
