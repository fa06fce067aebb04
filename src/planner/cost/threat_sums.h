#pragma once
/// The paper's threat sums at any point of a field, over every threat: the radar density
/// sum_i gain_i / d_i^4 and the SAM sum sum_j K_j dh_j / slant_j (equations 1-2), within a
/// stated relative error of the exact sums and in time that grows with the field like
/// N log N, not like N per point (split_sum.h). Small fields are summed exactly, threat by
/// threat, so that the paper's scenarios keep their recorded numbers to the last bit.
#include <array>
#include <memory>
#include <vector>

#include "planner/cost/split_sum.h"
#include "planner/threat_field.h"

namespace uav::planner {

struct ThreatSumOptions {
  /// Fields of at most this many threats are summed exactly (at 20 threats the exact loops are
  /// faster than any grid; the paper's scenarios stay bit-identical).
  size_t exactUpTo = 1000;
  /// Bound on |approximate - exact| / exact of every sum: the cutoff of the short-range part is
  /// set from it, and the grid (spacing, order) is the one tests/planner/threat_sums_test.cpp
  /// holds to it on uniform and clustered fields up to 20,000 threats.
  double relativeError = 1e-6;
  /// The smoothing length as a multiple of the mean spacing of the threats: trades the
  /// short-range work (more threats inside the cutoff) against the grid's size.
  double smoothingOverSpacing = 1.0;
  /// The grid's spacing as a multiple of the smoothing length (h / a). With 12-point Lagrange
  /// interpolation the error falls like (h / a)^8 to ^12; at 0.25 the tests measure at most
  /// 3.8e-7 (under half the bound) on uniform and clustered fields.
  double spacingOverSmoothing = 0.25;
};

class ThreatSums {
 public:
  explicit ThreatSums(const ThreatField& field, const ThreatSumOptions& options = {});
  ~ThreatSums();
  ThreatSums(ThreatSums&&) noexcept;
  ThreatSums& operator=(ThreatSums&&) noexcept;

  /// sum over radars of gain / d^4 at q (+infinity on a radar).
  double radar(const Vec2& q) const;
  /// sum over SAM sites of K dh / sqrt(d^2 + dh^2) at q.
  double sam(const Vec2& q) const;
  /// radar() and sam() at the three sample points of a segment, each the same to the last bit,
  /// in one pass over the threats near them (segmentCost's queries).
  void samples(const std::array<Vec2, 3>& q, std::array<double, 3>& radar,
               std::array<double, 3>& sam) const;
  /// True when the sums are the exact loops (small fields).
  bool exact() const { return exact_; }

  /// A threat popping up or withdrawn: the sums change with it, without rebuilding the grids
  /// (split_sum.h: add, remove). remove* return false when no such threat is summed.
  void add(const Radar& r);
  void add(const SamSite& s);
  bool remove(const Radar& r);
  bool remove(const SamSite& s);
  /// Threats added or removed since construction; each makes every query a little slower, so
  /// the owner rebuilds after many (Planner::kChangesBeforeRebuild).
  size_t changes() const { return changes_; }

 private:
  struct Split;
  bool exact_ = true;
  ThreatField exactField_;  ///< the threats of a small field, for the exact loops
  std::unique_ptr<Split> split_;
  size_t changes_ = 0;
};

}  // namespace uav::planner
