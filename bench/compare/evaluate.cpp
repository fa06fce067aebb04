#include "compare/evaluate.h"

#include <algorithm>
#include <cmath>

namespace uav::compare {

PathMetrics evaluatePath(const ThreatField& field, const Polyline& path, const Vec2& start,
                         const Vec2& goal, double pieceLength, double k) {
  PathMetrics m;
  if (path.size() < 2) return m;
  m.J = planner::polylineCost(field, path, pieceLength).weighted(k);
  m.Jfine = fineCost(field, path, pieceLength).weighted(k);
  m.length = planner::polylineLength(path);
  m.margin = field.radarMargin(path);
  const double tol = 1e-9 * field.battlefield.diagonal();
  m.found = m.margin > 0.0 && (path.front() - start).norm() <= tol &&
            (path.back() - goal).norm() <= tol && std::isfinite(m.J);
  return m;
}

}  // namespace uav::compare
