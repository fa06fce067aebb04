#include "planner/fine_cost.h"

#include <algorithm>
#include <cmath>

namespace uav::planner {

CostParts moveCost(const CostModel& model, const Vec2& a, const Vec2& b, double samPieceKm) {
  CostParts c = model.segment(a, b);
  c.sam *= c.fuel / samPieceKm;
  return c;
}

CostParts fineCost(const CostModel& model, const Polyline& path, double samPieceKm, double stepKm) {
  CostParts total;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const double len = (b - a).norm();
    const int n = ceilCount(len / stepKm, 1, 1 << 30);
    for (int j = 0; j < n; ++j) {
      const Vec2 p = a + (b - a) * (static_cast<double>(j) / n);
      const Vec2 q = j + 1 == n ? b : Vec2(a + (b - a) * (static_cast<double>(j + 1) / n));
      total += moveCost(model, p, q, samPieceKm);
    }
  }
  return total;
}

void addFineCost(const CostModel& model, double samPieceKm, Plan& plan) {
  if (!plan.found()) return;
  CostParts sum;
  for (PlanPart& part : plan.parts) {
    part.costFine = fineCost(model, part.points, samPieceKm);
    sum += *part.costFine;
  }
  plan.costFine = sum;
}

}  // namespace uav::planner
