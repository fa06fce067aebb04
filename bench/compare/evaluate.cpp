#include "compare/evaluate.h"

#include <algorithm>
#include <cmath>

namespace uav::compare {

CostParts moveCost(const ThreatField& field, const Vec2& a, const Vec2& b, double samPieceKm) {
  CostParts c = planner::segmentCost(field, a, b);
  c.sam *= c.fuel / samPieceKm;
  return c;
}

CostParts fineCost(const ThreatField& field, const Polyline& path, double samPieceKm,
                   double stepKm) {
  CostParts total;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / stepKm)));
    for (int j = 0; j < n; ++j) {
      const Vec2 p = a + (b - a) * (static_cast<double>(j) / n);
      const Vec2 q = j + 1 == n ? b : Vec2(a + (b - a) * (static_cast<double>(j + 1) / n));
      total += moveCost(field, p, q, samPieceKm);
    }
  }
  return total;
}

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
