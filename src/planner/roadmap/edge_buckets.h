#pragma once
/// The roadmap's edges by where they lie, so that a radar popping up or withdrawn changes only
/// the edges within its reach (Planner::apply at scale): a grid of buckets, each with its edges
/// (by their midpoints), a box that holds every point of them, and a floor under their radar
/// cost per km.
#include <cstdint>
#include <utility>
#include <vector>

#include "planner/cost/edge_cost.h"
#include "planner/roadmap/voronoi_roadmap.h"

namespace uav::planner {

class EdgeBuckets {
 public:
  /// About this many edges a bucket: a query looks at every bucket's box (0.03 ms for the
  /// 12,000 buckets of a 375,000-edge roadmap), then the caller at the edges of those reached.
  static constexpr size_t kEdgesPerBucket = 32;

  EdgeBuckets(const VoronoiRoadmap& map, const std::vector<CostParts>& costs);

  /// Follows the ids' moves of a change in place (VoronoiUpdater::EdgeChanges::moves): an
  /// appended id has no bucket until place() is called for it.
  void applyMoves(const std::vector<std::pair<uint32_t, uint32_t>>& moves);
  /// Edge e is new or has new geometry or costs: into the bucket of its midpoint, the box
  /// grown to hold it, the floor lowered to its radar cost per km.
  void place(uint32_t e, const VoronoiRoadmap& map, const CostParts& cost);
  /// Edge e's radar cost went down (a radar withdrawn): the floor follows.
  void lower(uint32_t e, const CostParts& cost);

  /// Per bucket: whether a radar at p of this gain and kill radius may come within the kill
  /// radius of one of its edges or add more than `share` of one's radar cost. Its term on an
  /// edge of length L is at most L gain / d^4 at distance d, and an edge's radar cost is at
  /// least L times its bucket's floor, so a bucket at distance d from p whose
  /// gain / (d^4 floor) is at most `share`, d beyond the kill radius, is not reached.
  std::vector<char> reach(const Vec2& p, double gain, double killRadius, double share) const;
  /// Whether edge e lies in a bucket `reach` marks (an edge not placed yet: no).
  bool reaches(const std::vector<char>& reach, uint32_t e) const {
    return bucketOf_[e] != kNone && reach[bucketOf_[e]];
  }

 private:
  static constexpr uint32_t kNone = UINT32_MAX;
  struct Bucket {
    std::vector<uint32_t> edges;
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};  ///< holds every point of its edges
    double floor = 1e300;                       ///< at most each safe edge's radar cost per km
  };
  uint32_t bucketAt(const Vec2& p) const;
  void take(uint32_t e);  ///< out of its bucket

  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  uint32_t columns_ = 1, rows_ = 1;
  std::vector<Bucket> buckets_;
  std::vector<uint32_t> bucketOf_;  ///< per edge
};

}  // namespace uav::planner
