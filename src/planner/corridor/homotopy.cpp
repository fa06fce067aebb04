#include "planner/corridor/homotopy.h"

#include <algorithm>
#include <cmath>

namespace uav::planner {
int windingNumber(const Polyline& loop, const Vec2& p) {
  // Sunday's crossing rule: +1 for an upward edge with p on its left, -1 for a downward edge
  // with p on its right.
  int wn = 0;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[(i + 1) % n];
    const double side = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && side > 0.0) ++wn;
    } else if (b.y() <= p.y() && side < 0.0) {
      --wn;
    }
  }
  return wn;
}

HomotopyChecker::HomotopyChecker(std::vector<Vec2> radarPositions)
    : points_(std::move(radarPositions)) {
  if (points_.empty()) return;
  Vec2 lo = points_.front(), hi = lo;
  for (const Vec2& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec2 extent = (hi - lo).cwiseMax(Vec2(1e-9, 1e-9));
  // About one radar per bucket.
  cell_ = std::max(std::sqrt(extent.x() * extent.y() / static_cast<double>(points_.size())),
                   1e-9 * std::max(extent.x(), extent.y()));
  origin_ = lo;
  nx_ = ceilCount(extent.x() / cell_, 0, 4096) + 1;
  ny_ = ceilCount(extent.y() / cell_, 0, 4096) + 1;
  nx_ = std::min(nx_, 4096);
  ny_ = std::min(ny_, 4096);
  buckets_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (uint32_t i = 0; i < points_.size(); ++i) {
    const int x = clampedCell((points_[i].x() - origin_.x()) / cell_, nx_);
    const int y = clampedCell((points_[i].y() - origin_.y()) / cell_, ny_);
    buckets_[static_cast<size_t>(y) * nx_ + x].push_back(i);
  }
}

bool HomotopyChecker::sameClass(const Polyline& a, const Polyline& b) const {
  if (points_.empty()) return true;
  // Paths built from one graph share their first and last stretches point for point: the loop
  // need only close round the part where they differ.
  size_t head = 0;
  while (head + 1 < a.size() && head + 1 < b.size() && a[head + 1] == b[head + 1]) ++head;
  size_t tail = 0;
  while (tail + 1 < a.size() - head && tail + 1 < b.size() - head &&
         a[a.size() - 2 - tail] == b[b.size() - 2 - tail])
    ++tail;
  Polyline loop(a.begin() + static_cast<long>(head), a.end() - static_cast<long>(tail));
  loop.insert(loop.end(), b.rbegin() + static_cast<long>(tail), b.rend() - static_cast<long>(head));
  Vec2 lo = loop.front(), hi = lo;
  for (const Vec2& p : loop) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  auto bucket = [&](double v, double o, int n) { return clampedCell((v - o) / cell_, n); };
  const int x0 = bucket(lo.x(), origin_.x(), nx_), x1 = bucket(hi.x(), origin_.x(), nx_);
  const int y0 = bucket(lo.y(), origin_.y(), ny_), y1 = bucket(hi.y(), origin_.y(), ny_);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      for (uint32_t i : buckets_[static_cast<size_t>(y) * nx_ + x]) {
        const Vec2& p = points_[i];
        if (p.x() < lo.x() || p.x() > hi.x() || p.y() < lo.y() || p.y() > hi.y()) continue;
        if (windingNumber(loop, p) != 0) return false;
      }
    }
  }
  return true;
}

}  // namespace uav::planner
