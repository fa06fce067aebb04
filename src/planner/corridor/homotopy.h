#pragma once
/// Homotopy classes of paths among the kill discs: which way round each radar a path goes.
#include <cstdint>
#include <vector>

#include "planner/geometry.h"

namespace uav::planner {

/// Winding number of the closed polygon `loop` (last point joined to the first) around p.
int windingNumber(const Polyline& loop, const Vec2& p);

/// The radar positions, bucketed, so that a loop's winding numbers are computed only for the
/// radars inside its bounding box.
class HomotopyChecker {
 public:
  explicit HomotopyChecker(std::vector<Vec2> radarPositions);

  /// True when the paths a and b, which share their ends, go round every radar the same way:
  /// the loop a, then b backwards, winds zero times around each.
  bool sameClass(const Polyline& a, const Polyline& b) const;

 private:
  std::vector<Vec2> points_;
  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<uint32_t>> buckets_;
};

}  // namespace uav::planner
