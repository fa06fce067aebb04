#pragma once
/// A uniform grid over the threats of a field, so that the APF's force and the kill-zone checks
/// of each 1 km step visit only the threats near the step, not all of them. Answers are exactly
/// those of the plain loops over the field (same threats, same order of summation).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "planner/threat_field.h"

namespace uav::planner {

class ThreatIndex {
 public:
  /// Indexes `field` (copying what it needs: the index stays valid when the field moves).
  /// `reach` (km) is the largest distance beyond a threat's edge at which forThreatsNear must
  /// still find it: the APF's rho0.
  ThreatIndex(const ThreatField& field, double reach);

  /// True when the segment [a, b] comes within r0 of some radar (touching counts): the same
  /// answer as field().radarMargin(a, b) <= 0.
  bool lethal(const Vec2& a, const Vec2& b) const;
  /// True when any step of the polyline is lethal.
  bool lethal(const Polyline& line) const;
  /// field.radarMargin(a, b), the very same number: the radars listed near a are enough when
  /// the nearest kill circle is within the reach of the segment (always, in a dense field);
  /// otherwise every radar is visited.
  double radarMargin(const Vec2& a, const Vec2& b) const;
  /// The least of margin(i) over the radars, where margin(i) is radar i's margin from the
  /// segment [a, b] or +infinity (a radar the caller leaves out): exactly the minimum over every
  /// radar, visiting only those near a when it is within the reach (as radarMargin).
  template <typename MarginFn>
  double leastRadarMargin(const Vec2& a, const Vec2& b, MarginFn&& margin) const;

  /// Threat changes, kept equal to an index built from the changed field (same answers, same
  /// visiting order) in time that does not grow with the field. The field's indices change as
  /// the planner changes them: a radar or SAM site is appended; removing radar i (site j) moves
  /// the last radar (site) to i (j).
  void addRadar(const Radar& r);
  void addSam(const SamSite& s);
  void removeRadar(uint32_t i);
  void removeSam(uint32_t j);

  /// Calls f(i) for each radar i whose kill circle lies within `reach` of p, then g(j) for each
  /// SAM site j within `reach` of p, each in increasing index order.
  template <typename RadarFn, typename SamFn>
  void forThreatsNear(const Vec2& p, RadarFn&& f, SamFn&& g) const;

 private:
  struct Cell {
    std::vector<uint32_t> radars;  ///< radars whose reach disc overlaps the cell, ascending
    std::vector<uint32_t> sams;    ///< SAM sites whose reach disc overlaps the cell, ascending
  };
  /// Cell of a point, clamped to the grid (points off the grid use its border cells, whose lists
  /// cover everything that reaches beyond the border).
  size_t cellOf(const Vec2& p) const;
  void cellRange(double lo, double hi, int axis, int& first, int& last) const;
  /// Calls f(cell) for each reach-grid cell the disc (c, r) overlaps.
  template <typename F>
  void forCellsOf(const Vec2& c, double r, F&& f);

  std::vector<Vec2> radarPos_;
  std::vector<double> radarKill_;
  std::vector<Vec2> samPos_;
  size_t samCount_ = 0;
  double reach_;
  double maxKill_ = 0.0;  ///< largest kill radius, km
  Vec2 origin_{0.0, 0.0};
  double cellSize_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<Cell> cells_;
  bool useGrid_ = false;  ///< few threats: plain loops are faster than the grid
  // The kill-zone grid: cells sized by the kill radii and the radars' density (not by the APF's
  // reach, which would list thousands of radars per cell in a dense field), each listing the
  // radars whose kill disc overlaps it (CSR), walked along a segment column by column.
  Vec2 killOrigin_{0.0, 0.0};
  double killCell_ = 1.0;
  int killNx_ = 1, killNy_ = 1;
  // The kill grid lists slots, not radar indices, so that a change touches no list: a removed
  // radar's slot gets kill radius -infinity (it never hits), an added radar a new slot in
  // killAdded_ (tested by every query: few, until the planner rebuilds).
  std::vector<uint32_t> killStart_, killSlots_, killAdded_;
  std::vector<Vec2> killPos_;
  std::vector<double> killRadius_;
  std::vector<uint32_t> slotOfRadar_;
};

/// True when every point of `path` lies in `battlefield` (to 1e-9 of its diagonal) and no
/// segment comes within r0 of a radar: a path that may be flown.
bool flyable(const Rect& battlefield, const ThreatIndex& index, const Polyline& path);

template <typename MarginFn>
double ThreatIndex::leastRadarMargin(const Vec2& a, const Vec2& b, MarginFn&& margin) const {
  double least = INFINITY;
  if (useGrid_) {
    // A radar within margin m of the segment is within m + r0 + |ab| of a; when that is at most
    // reach + r0 its reach disc holds a, and a's cell lists it.
    for (uint32_t i : cells_[cellOf(a)].radars) least = std::min(least, margin(i));
    if (least <= reach_ - (b - a).norm()) return least;
    least = INFINITY;
  }
  for (uint32_t i = 0; i < radarPos_.size(); ++i) least = std::min(least, margin(i));
  return least;
}

template <typename RadarFn, typename SamFn>
void ThreatIndex::forThreatsNear(const Vec2& p, RadarFn&& f, SamFn&& g) const {
  if (!useGrid_) {
    for (uint32_t i = 0; i < radarPos_.size(); ++i) f(i);
    for (uint32_t j = 0; j < samCount_; ++j) g(j);
    return;
  }
  const Cell& c = cells_[cellOf(p)];
  for (uint32_t i : c.radars) f(i);
  for (uint32_t j : c.sams) g(j);
}

}  // namespace uav::planner
