// The roadmap's edges in a grid of buckets, each with a box and a floor under its edges'
// radar cost per km: the reach of a threat change in place.
#include "planner/roadmap/edge_buckets.h"

#include <algorithm>
#include <cmath>

namespace uav::planner {

namespace {

/// Radar cost per km of a safe edge of some length; lethal and pointlike edges bound nothing
/// (a lethal edge's cost is infinite, and one that stops being lethal is costed anew).
bool radarPerKm(const CostParts& c, double& perKm) {
  if (c.lethal || !(c.fuel > 0.0) || !std::isfinite(c.radar)) return false;
  perKm = c.radar / c.fuel;
  return true;
}

}  // namespace

EdgeBuckets::EdgeBuckets(const VoronoiRoadmap& map, const std::vector<CostParts>& costs) {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Vec2& n : map.nodes) {
    lo = lo.cwiseMin(n);
    hi = hi.cwiseMax(n);
  }
  if (map.nodes.empty()) lo = hi = Vec2(0.0, 0.0);
  const double w = std::max(hi.x() - lo.x(), 1e-9), h = std::max(hi.y() - lo.y(), 1e-9);
  const double cells = std::max<double>(
      1.0, static_cast<double>(map.edges.size()) / static_cast<double>(kEdgesPerBucket));
  cell_ = std::sqrt(w * h / cells);
  columns_ = static_cast<uint32_t>(std::clamp(std::ceil(w / cell_), 1.0, 1.0e4));
  rows_ = static_cast<uint32_t>(std::clamp(std::ceil(h / cell_), 1.0, 1.0e4));
  cell_ = std::max(w / columns_, h / rows_);
  origin_ = lo;
  buckets_.assign(static_cast<size_t>(columns_) * rows_, Bucket{});
  bucketOf_.assign(map.edges.size(), kNone);
  for (uint32_t e = 0; e < map.edges.size(); ++e) place(e, map, costs[e]);
}

uint32_t EdgeBuckets::bucketAt(const Vec2& p) const {
  const auto clampTo = [](double v, uint32_t n) -> uint32_t {  // a NaN to cell 0, not to UB
    if (!(v > 0.0)) return 0;
    return v >= static_cast<double>(n - 1) ? n - 1 : static_cast<uint32_t>(v);
  };
  return clampTo(std::floor((p.y() - origin_.y()) / cell_), rows_) * columns_ +
         clampTo(std::floor((p.x() - origin_.x()) / cell_), columns_);
}

void EdgeBuckets::take(uint32_t e) {
  if (bucketOf_[e] == kNone) return;
  std::vector<uint32_t>& list = buckets_[bucketOf_[e]].edges;
  list.erase(std::find(list.begin(), list.end(), e));
  bucketOf_[e] = kNone;
}

void EdgeBuckets::applyMoves(const std::vector<std::pair<uint32_t, uint32_t>>& moves) {
  constexpr uint32_t kAppended = UINT32_MAX;  // VoronoiUpdater::EdgeChanges::kAppended
  for (const auto& [from, to] : moves) {
    if (from == kAppended) {
      bucketOf_.push_back(kNone);
      continue;
    }
    take(to);  // the removed edge
    if (from != to && bucketOf_[from] != kNone) {
      std::vector<uint32_t>& list = buckets_[bucketOf_[from]].edges;
      *std::find(list.begin(), list.end(), from) = to;
      bucketOf_[to] = bucketOf_[from];
    }
    bucketOf_.pop_back();
  }
}

void EdgeBuckets::place(uint32_t e, const VoronoiRoadmap& map, const CostParts& cost) {
  take(e);
  const Vec2 a = map.edgeStart(map.edges[e]), b = map.edgeEnd(map.edges[e]);
  const uint32_t k = bucketAt(0.5 * (a + b));
  Bucket& bucket = buckets_[k];
  bucket.edges.push_back(e);
  bucket.lo = bucket.lo.cwiseMin(a).cwiseMin(b);
  bucket.hi = bucket.hi.cwiseMax(a).cwiseMax(b);
  bucketOf_[e] = k;
  lower(e, cost);
}

void EdgeBuckets::lower(uint32_t e, const CostParts& cost) {
  double perKm = 0.0;
  if (bucketOf_[e] != kNone && radarPerKm(cost, perKm))
    buckets_[bucketOf_[e]].floor = std::min(buckets_[bucketOf_[e]].floor, perKm);
}

std::vector<char> EdgeBuckets::reach(const Vec2& p, double gain, double killRadius,
                                     double share) const {
  std::vector<char> reached(buckets_.size(), 0);
  for (size_t k = 0; k < buckets_.size(); ++k) {
    const Bucket& bucket = buckets_[k];
    const Vec2 gap = (bucket.lo - p).cwiseMax(p - bucket.hi).cwiseMax(Vec2(0.0, 0.0));
    const double d2 = gap.squaredNorm();
    // Beyond the kill radius (with a margin for the roundings of both distances) and adding at
    // most `share` of the cheapest edge's radar cost: nothing of it is needed.
    const bool far =
        d2 > 1.0001 * killRadius * killRadius + 1e-9 && gain <= share * bucket.floor * d2 * d2;
    reached[k] = !far;
  }
  return reached;
}

}  // namespace uav::planner
