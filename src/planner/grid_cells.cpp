#include "planner/grid_cells.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace uav::planner {
namespace {

/// The cell size that cuts the battlefield into kMaxGridCells cells, rounded up to a metre.
double leastGridCell(const Rect& battlefield) {
  const double least = std::sqrt(battlefield.width() * battlefield.height() / kMaxGridCells);
  return std::ceil(least * 1000.0) / 1000.0;
}

}  // namespace

double defaultGridCell(const Rect& battlefield) {
  constexpr double kDefault = 20.0;
  if (gridCellProblem(battlefield, kDefault).empty()) return kDefault;
  double cell = leastGridCell(battlefield);
  while (!gridCellProblem(battlefield, cell).empty()) cell += 0.001;  // rounding of the counts
  return cell;
}

std::string gridCellProblem(const Rect& battlefield, double cellKm) {
  const double cells = std::max(1.0, std::round(battlefield.width() / cellKm)) *
                       std::max(1.0, std::round(battlefield.height() / cellKm));
  if (cells <= kMaxGridCells) return "";
  std::ostringstream o;
  o << std::setprecision(15) << cellKm << " km cuts the battlefield into " << cells
    << " cells; at most 4e6 are allowed (raise it to " << leastGridCell(battlefield)
    << " km or more)";
  return o.str();
}

}  // namespace uav::planner
