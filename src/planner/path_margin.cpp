// clearMargin: the least radar margin of a path, the same number as every radar visited from
// every segment, by a branch and bound over the path's segments.
#include <algorithm>
#include <cmath>
#include <optional>

#include "planner/plan.h"

namespace uav::planner {
namespace {

/// Radar r's margin from segment i of the path.
double segmentMargin(const Polyline& path, size_t i, const Radar& r, double tol) {
  const Vec2 a = path[i], b = path[i + 1];
  const size_t last = path.size() - 2;
  // An end on the circle, left (or reached) along a direction away from the radar: the segment
  // is nearest the radar at that end, exactly on the circle, and clear elsewhere.
  const bool startOn = i == 0 && std::abs((a - r.position).norm() - r.killRadius) <= tol &&
                       (b - a).dot(a - r.position) > 0.0;
  const bool goalOn = i == last && std::abs((b - r.position).norm() - r.killRadius) <= tol &&
                      (a - b).dot(b - r.position) > 0.0;
  return startOn || goalOn ? INFINITY
                           : killMargin(distancePointSegment(a, b, r.position), r.killRadius);
}

/// The least margin of the segments of a path with a threat index. A margin is a distance (from
/// the segment to the nearest kill circle), so a segment whose margin m is known exactly bounds
/// every point within d of it from below by m - d. The search takes the middle segment of a run
/// exactly, and looks into either half only when the segments taken on its two sides do not
/// bound it above the least so far. A path that runs far from every radar (a clustered field's
/// empty stretches), whose segments each need every radar, is settled by a few segments taken
/// exactly.
class PathMarginSearch {
 public:
  PathMarginSearch(const ThreatField& field, const Polyline& path, const ThreatIndex& index)
      : field_(field), path_(path), index_(index), tol_(field.battlefield.tolerance()) {}

  double least() {
    search(0, path_.size() - 1, std::nullopt, std::nullopt);
    return least_;
  }

 private:
  /// A segment taken exactly.
  struct Anchor {
    size_t segment;
    double margin;
  };

  size_t lastSegment() const { return path_.size() - 2; }
  double marginOf(size_t i, uint32_t k) const {
    return segmentMargin(path_, i, field_.radars[k], tol_);
  }

  /// A lower bound on segment i's margin from the anchor: at least m - d at every point within d
  /// of the anchor's segment, and a segment's points are within the farther end's distance. Up
  /// to the last bits of the distances: lowered by the field's tolerance and 1e-9 of its size.
  double boundFrom(const std::optional<Anchor>& anchor, size_t i) const {
    if (!anchor) return -INFINITY;
    // The first and last segments leave out the circles their ends lie on: their margin bounds
    // nothing else.
    if (anchor->segment == 0 || anchor->segment == lastSegment()) return -INFINITY;
    const Vec2 a = path_[anchor->segment], b = path_[anchor->segment + 1];
    const double d =
        std::max(distancePointSegment(a, b, path_[i]), distancePointSegment(a, b, path_[i + 1]));
    const double m = anchor->margin;
    return m - d - (tol_ + 1e-9 * (std::abs(m) + d));
  }

  /// Whether some segment of [lo, hi) may have a margin below the least so far, by what the
  /// anchors on either side of the run bound.
  bool mayLower(size_t lo, size_t hi, const std::optional<Anchor>& left,
                const std::optional<Anchor>& right) const {
    for (size_t i = lo; i < hi; ++i)
      if (!(std::max(boundFrom(left, i), boundFrom(right, i)) >= least_)) return true;
    return false;
  }

  /// The segments [lo, hi), between the anchors `left` and `right` (none at the path's ends).
  void search(size_t lo, size_t hi, const std::optional<Anchor>& left,
              const std::optional<Anchor>& right) {
    if (lo >= hi || !mayLower(lo, hi, left, right)) return;
    const size_t mid = lo + (hi - lo) / 2;
    const double m = index_.leastRadarMargin(path_[mid], path_[mid + 1],
                                             [&](uint32_t k) { return marginOf(mid, k); });
    least_ = std::min(least_, m);
    const Anchor here{mid, m};
    search(lo, mid, left, here);
    search(mid + 1, hi, here, right);
  }

  const ThreatField& field_;
  const Polyline& path_;
  const ThreatIndex& index_;
  const double tol_;
  double least_ = INFINITY;
};

}  // namespace

double clearMargin(const ThreatField& field, const Polyline& path, const ThreatIndex* index) {
  if (path.size() < 2) return field.radarMargin(path.empty() ? Vec2(0, 0) : path.front());
  if (index) return PathMarginSearch(field, path, *index).least();
  const double tol = field.battlefield.tolerance();
  double margin = INFINITY;
  for (size_t i = 0; i + 1 < path.size(); ++i)
    for (const Radar& r : field.radars) margin = std::min(margin, segmentMargin(path, i, r, tol));
  return margin;
}

}  // namespace uav::planner
