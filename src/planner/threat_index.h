#pragma once
/// A uniform grid over the threats of a field, so that the APF's force and the kill-zone checks
/// of each 1 km step visit only the threats near the step, not all of them. Answers are exactly
/// those of the plain loops over the field (same threats, same order of summation).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "planner/float_to_int.h"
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
  /// field.radarMargin(a, b), the very same number (leastRadarMargin).
  double radarMargin(const Vec2& a, const Vec2& b) const;
  /// The least of margin(i) over the radars, where margin(i) is radar i's margin from the
  /// segment [a, b], or more (+infinity for a radar the caller leaves out): exactly the minimum
  /// over every radar, visiting the kill-grid cells ever farther around the segment until the
  /// least lies within them (a dense field's nearest circle is a cell or so away).
  template <typename MarginFn>
  double leastRadarMargin(const Vec2& a, const Vec2& b, MarginFn&& margin) const;
  /// The least of margin(i) over every radar when it is below `cap`, to the bit; otherwise some
  /// value at least `cap`. Only the kill-grid cells within `cap` of the segment are visited (a
  /// radar's margin is the distance from the segment to its kill circle, whose nearest point
  /// lies in a cell listing it); every radar when `cap` is infinite or that region is most of
  /// the grid.
  template <typename MarginFn>
  double radarMarginBelow(const Vec2& a, const Vec2& b, MarginFn&& margin, double cap) const;

  /// Threat changes, kept equal to an index built from the changed field (same answers, same
  /// visiting order) in time that does not grow with the field. The field's indices change as
  /// the planner changes them: a radar or SAM site is appended; removing radar i (site j) moves
  /// the last radar (site) to i (j).
  void addRadar(const Radar& r);
  void addSam(const SamSite& s);
  void removeRadar(uint32_t i);
  void removeSam(uint32_t j);

  /// Calls f(centre, edge) for each radar whose kill circle lies within `reach` of p (edge: its
  /// kill radius), then for each SAM site within `reach` of p (edge 0), each in increasing index
  /// order. Others may come too (those listed in p's cell); the caller tests the distance. The
  /// index's own copies are passed: compact, where the field's threats are wide structs.
  template <typename EdgeFn>
  void forThreatEdgesNear(const Vec2& p, EdgeFn&& f) const;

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
  /// Calls stop(slot) for each kill-grid slot listed in a cell that holds a point within
  /// `reach` of the segment [a, b] (and every slot added since the build), until it returns
  /// true; returns whether it did. Slots may come more than once (a circle over several cells).
  template <typename SlotFn>
  bool anyKillSlotNear(const Vec2& a, const Vec2& b, double reach, SlotFn&& stop) const;
  /// radarMarginBelow, telling whether it visited every radar (then the least is exact
  /// whatever the cap).
  template <typename MarginFn>
  double marginWithin(const Vec2& a, const Vec2& b, MarginFn&& margin, double cap,
                      bool& everyRadar) const;
  /// The kill-grid cells that hold a point within `reach` of [a, b]: about what
  /// anyKillSlotNear visits, to choose it or every radar.
  double killCellsNear(const Vec2& a, const Vec2& b, double reach) const;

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
  static constexpr uint32_t kNoRadar = UINT32_MAX;
  std::vector<uint32_t> radarOfSlot_;  ///< kNoRadar for a removed radar's slot
};

/// True when every point of `path` lies in `battlefield` (to 1e-9 of its diagonal) and no
/// segment comes within r0 of a radar: a path that may be flown.
bool flyable(const Rect& battlefield, const ThreatIndex& index, const Polyline& path);

template <typename MarginFn>
double ThreatIndex::marginWithin(const Vec2& a, const Vec2& b, MarginFn&& margin, double cap,
                                 bool& everyRadar) const {
  double least = INFINITY;
  // The region a little wider than cap, so that a circle whose margin rounds below cap is
  // never missed for the last bits of a distance.
  const double reach = std::max(cap, 0.0) + 1e-6 * killCell_;
  everyRadar = !useGrid_ || killStart_.empty() || !(reach < INFINITY) ||
               4.0 * killCellsNear(a, b, reach) >= double(killNx_) * killNy_;
  if (everyRadar) {
    for (uint32_t i = 0; i < radarPos_.size(); ++i) least = std::min(least, margin(i));
    return least;
  }
  anyKillSlotNear(a, b, reach, [&](uint32_t slot) {
    const uint32_t i = radarOfSlot_[slot];
    if (i != kNoRadar) least = std::min(least, margin(i));
    return false;
  });
  return least;
}

template <typename MarginFn>
double ThreatIndex::radarMarginBelow(const Vec2& a, const Vec2& b, MarginFn&& margin,
                                     double cap) const {
  bool everyRadar = false;
  return marginWithin(a, b, margin, cap, everyRadar);
}

template <typename MarginFn>
double ThreatIndex::leastRadarMargin(const Vec2& a, const Vec2& b, MarginFn&& margin) const {
  // Caps growing fourfold from a cell: the least below a search's cap is the least, and the
  // search over most of the grid visits every radar.
  for (double cap = killCell_;; cap *= 4.0) {
    bool everyRadar = false;
    const double least = marginWithin(a, b, margin, cap, everyRadar);
    if (least < cap || everyRadar) return least;
  }
}

template <typename SlotFn>
bool ThreatIndex::anyKillSlotNear(const Vec2& a, const Vec2& b, double reach, SlotFn&& stop) const {
  for (uint32_t slot : killAdded_)
    if (stop(slot)) return true;
  if (killStart_.empty()) return false;  // no radars when built
  // The cells are found column by column: the y-range of the segment's points whose x lies
  // within `reach` of the column, widened by `reach` and a cell's rounding. Columns clamped
  // at the grid's border also hold what lies beyond them.
  const double r = reach / killCell_;
  const double ax = (a.x() - killOrigin_.x()) / killCell_,
               ay = (a.y() - killOrigin_.y()) / killCell_;
  const double bx = (b.x() - killOrigin_.x()) / killCell_,
               by = (b.y() - killOrigin_.y()) / killCell_;
  const int x0 = clampedCell(std::min(ax, bx) - r, killNx_);
  const int x1 = clampedCell(std::max(ax, bx) + r, killNx_);
  for (int x = x0; x <= x1; ++x) {
    double ylo = std::min(ay, by), yhi = std::max(ay, by);
    if (bx != ax && x != 0 && x != killNx_ - 1) {
      const double t0 = std::clamp((x - r - ax) / (bx - ax), 0.0, 1.0);
      const double t1 = std::clamp((x + 1 + r - ax) / (bx - ax), 0.0, 1.0);
      const double ya = ay + t0 * (by - ay), yb = ay + t1 * (by - ay);
      ylo = std::max(ylo, std::min(ya, yb) - 1e-9);
      yhi = std::min(yhi, std::max(ya, yb) + 1e-9);
    }
    const int y0 = clampedCell(ylo - r, killNy_), y1 = clampedCell(yhi + r, killNy_);
    const size_t column = static_cast<size_t>(x) * killNy_;
    for (uint32_t k = killStart_[column + y0]; k < killStart_[column + y1 + 1]; ++k)
      if (stop(killSlots_[k])) return true;
  }
  return false;
}

template <typename EdgeFn>
void ThreatIndex::forThreatEdgesNear(const Vec2& p, EdgeFn&& f) const {
  if (!useGrid_) {
    for (uint32_t i = 0; i < radarPos_.size(); ++i) f(radarPos_[i], radarKill_[i]);
    for (uint32_t j = 0; j < samCount_; ++j) f(samPos_[j], 0.0);
    return;
  }
  const Cell& c = cells_[cellOf(p)];
  for (uint32_t i : c.radars) f(radarPos_[i], radarKill_[i]);
  for (uint32_t j : c.sams) f(samPos_[j], 0.0);
}

}  // namespace uav::planner
