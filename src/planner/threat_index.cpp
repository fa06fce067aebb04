#include "planner/threat_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uav::planner {
namespace {
constexpr size_t kGridThreshold = 32;  // below this many threats, plain loops win
constexpr size_t kMaxCells = 1 << 20;

/// The cells [first, last] of a row of n cells of size `cell` from `origin` that cover
/// [lo, hi], clamped to the row.
void cellSpan(double lo, double hi, double origin, double cell, int n, int& first, int& last) {
  first = clampedCell((lo - origin) / cell, n);
  last = clampedCell((hi - origin) / cell, n);
}
}  // namespace

ThreatIndex::ThreatIndex(const ThreatField& field, double reach) : reach_(std::max(reach, 0.0)) {
  for (const Radar& r : field.radars) {
    radarPos_.push_back(r.position);
    radarKill_.push_back(r.killRadius);
    maxKill_ = std::max(maxKill_, r.killRadius);
  }
  for (const SamSite& sam : field.sams) samPos_.push_back(sam.position);
  samCount_ = field.sams.size();
  killPos_ = radarPos_;
  killRadius_ = radarKill_;
  slotOfRadar_.resize(radarPos_.size());
  for (uint32_t i = 0; i < slotOfRadar_.size(); ++i) slotOfRadar_[i] = i;
  radarOfSlot_ = slotOfRadar_;
  const size_t n = field.threatCount();
  useGrid_ = n >= kGridThreshold;
  if (!useGrid_) return;

  // The grid covers every threat's reach disc; a query point off it can reach no threat.
  const double radius = reach_ + maxKill_;
  Vec2 lo = field.threatPosition(0), hi = lo;
  for (size_t i = 1; i < n; ++i) {
    lo = lo.cwiseMin(field.threatPosition(i));
    hi = hi.cwiseMax(field.threatPosition(i));
  }
  lo -= Vec2::Constant(radius + 1.0);
  hi += Vec2::Constant(radius + 1.0);
  const Vec2 extent = hi - lo;
  // Cells of half the reach: a cell lists the threats within the reach of some point of it, and
  // a smaller cell lists fewer beyond the reach of a given point (5.4 against 8.1 times the
  // reach squared, per unit of density), which every APF step visits; each threat is listed in
  // 36 cells rather than 16.
  cellSize_ = std::max(
      {0.5 * radius, 1.0, std::sqrt(extent.x() * extent.y() / static_cast<double>(kMaxCells))});
  origin_ = lo;
  nx_ = ceilCount(extent.x() / cellSize_, 1, 1 << 30);
  ny_ = ceilCount(extent.y() / cellSize_, 1, 1 << 30);
  cells_.assign(static_cast<size_t>(nx_) * ny_, Cell{});

  auto insert = [&](const Vec2& c, double r, bool radar, uint32_t id) {
    forCellsOf(c, r, [&](Cell& cell) { (radar ? cell.radars : cell.sams).push_back(id); });
  };
  // Inserted in index order, so every cell's lists are ascending.
  for (uint32_t i = 0; i < field.radars.size(); ++i)
    insert(field.radars[i].position, reach_ + field.radars[i].killRadius, true, i);
  for (uint32_t j = 0; j < field.sams.size(); ++j) insert(field.sams[j].position, reach_, false, j);

  if (field.radars.empty()) return;
  Vec2 klo = radarPos_[0], khi = klo;
  for (const Vec2& p : radarPos_) {
    klo = klo.cwiseMin(p);
    khi = khi.cwiseMax(p);
  }
  klo -= Vec2::Constant(maxKill_ + 1.0);
  khi += Vec2::Constant(maxKill_ + 1.0);
  const Vec2 kext = khi - klo;
  const double spacing = std::sqrt(kext.x() * kext.y() / static_cast<double>(radarPos_.size()));
  killCell_ = std::max({2.0 * maxKill_, spacing, 1e-6,
                        std::sqrt(kext.x() * kext.y() / static_cast<double>(kMaxCells))});
  killOrigin_ = klo;
  killNx_ = ceilCount(kext.x() / killCell_, 1, 1 << 30);
  killNy_ = ceilCount(kext.y() / killCell_, 1, 1 << 30);
  killStart_.assign(static_cast<size_t>(killNx_) * killNy_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {  // count, then fill (radar order kept in every cell)
    std::vector<uint32_t> fill(killStart_.begin(), killStart_.end() - 1);
    if (pass == 1) killSlots_.resize(killStart_.back());
    for (uint32_t i = 0; i < radarPos_.size(); ++i) {
      const double r = radarKill_[i];
      int x0, x1, y0, y1;
      cellSpan(radarPos_[i].x() - r, radarPos_[i].x() + r, killOrigin_.x(), killCell_, killNx_, x0,
               x1);
      cellSpan(radarPos_[i].y() - r, radarPos_[i].y() + r, killOrigin_.y(), killCell_, killNy_, y0,
               y1);
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y) {
          const size_t c = static_cast<size_t>(x) * killNy_ + y;
          if (pass == 0)
            ++killStart_[c + 1];
          else
            killSlots_[fill[c]++] = i;
        }
    }
    if (pass == 0)
      for (size_t c = 1; c < killStart_.size(); ++c) killStart_[c] += killStart_[c - 1];
  }
}

template <typename F>
void ThreatIndex::forCellsOf(const Vec2& c, double r, F&& f) {
  int x0, x1, y0, y1;
  cellRange(c.x() - r, c.x() + r, 0, x0, x1);
  cellRange(c.y() - r, c.y() + r, 1, y0, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) f(cells_[static_cast<size_t>(y) * nx_ + x]);
}

namespace {
void insertSorted(std::vector<uint32_t>& v, uint32_t id) {
  v.insert(std::lower_bound(v.begin(), v.end(), id), id);
}
void eraseSorted(std::vector<uint32_t>& v, uint32_t id) {
  const auto it = std::lower_bound(v.begin(), v.end(), id);
  if (it != v.end() && *it == id) v.erase(it);
}
}  // namespace

void ThreatIndex::addRadar(const Radar& r) {
  const auto i = static_cast<uint32_t>(radarPos_.size());
  radarPos_.push_back(r.position);
  radarKill_.push_back(r.killRadius);
  slotOfRadar_.push_back(static_cast<uint32_t>(killPos_.size()));
  killAdded_.push_back(static_cast<uint32_t>(killPos_.size()));
  radarOfSlot_.push_back(i);
  killPos_.push_back(r.position);
  killRadius_.push_back(r.killRadius);
  if (useGrid_)
    forCellsOf(r.position, reach_ + r.killRadius, [&](Cell& c) { c.radars.push_back(i); });
}

void ThreatIndex::addSam(const SamSite& s) {
  const auto j = static_cast<uint32_t>(samCount_++);
  samPos_.push_back(s.position);
  if (useGrid_) forCellsOf(s.position, reach_, [&](Cell& c) { c.sams.push_back(j); });
}

void ThreatIndex::removeRadar(uint32_t i) {
  const auto last = static_cast<uint32_t>(radarPos_.size() - 1);
  if (useGrid_) {
    forCellsOf(radarPos_[i], reach_ + radarKill_[i], [&](Cell& c) { eraseSorted(c.radars, i); });
    if (i != last) {
      forCellsOf(radarPos_[last], reach_ + radarKill_[last], [&](Cell& c) {
        eraseSorted(c.radars, last);
        insertSorted(c.radars, i);
      });
    }
  }
  killRadius_[slotOfRadar_[i]] = -std::numeric_limits<double>::infinity();
  radarOfSlot_[slotOfRadar_[i]] = kNoRadar;
  if (i != last) radarOfSlot_[slotOfRadar_[last]] = i;
  radarPos_[i] = radarPos_[last];
  radarKill_[i] = radarKill_[last];
  slotOfRadar_[i] = slotOfRadar_[last];
  radarPos_.pop_back();
  radarKill_.pop_back();
  slotOfRadar_.pop_back();
}

void ThreatIndex::removeSam(uint32_t j) {
  const auto last = static_cast<uint32_t>(samCount_ - 1);
  if (useGrid_) {
    forCellsOf(samPos_[j], reach_, [&](Cell& c) { eraseSorted(c.sams, j); });
    if (j != last) {
      forCellsOf(samPos_[last], reach_, [&](Cell& c) {
        eraseSorted(c.sams, last);
        insertSorted(c.sams, j);
      });
    }
  }
  samPos_[j] = samPos_[last];
  samPos_.pop_back();
  --samCount_;
}

void ThreatIndex::cellRange(double lo, double hi, int axis, int& first, int& last) const {
  cellSpan(lo, hi, axis == 0 ? origin_.x() : origin_.y(), cellSize_, axis == 0 ? nx_ : ny_, first,
           last);
}

size_t ThreatIndex::cellOf(const Vec2& p) const {
  int x, x1, y, y1;
  cellRange(p.x(), p.x(), 0, x, x1);
  cellRange(p.y(), p.y(), 1, y, y1);
  return static_cast<size_t>(y) * nx_ + x;
}

bool ThreatIndex::lethal(const Vec2& a, const Vec2& b) const {
  if (!useGrid_) {
    for (uint32_t i = 0; i < radarPos_.size(); ++i)
      if (killMargin(distancePointSegment(a, b, radarPos_[i]), radarKill_[i]) <= 0.0) return true;
    return false;
  }
  // Every point of the segment lies in a kill-grid cell the segment crosses, and every radar
  // within r0 of that point is listed in that cell.
  const double length = (b - a).norm();
  return anyKillSlotNear(a, b, 0.0, [&](uint32_t slot) {
    // A circle farther from a than its radius and the segment's length, by more than any
    // rounding, is missed (most of those listed, for a flight step): spared the exact distance.
    const double reach = killRadius_[slot] + length;
    if ((killPos_[slot] - a).squaredNorm() > reach * reach * (1.0 + 1e-12)) return false;
    return killMargin(distancePointSegment(a, b, killPos_[slot]), killRadius_[slot]) <= 0.0;
  });
}

double ThreatIndex::killCellsNear(const Vec2& a, const Vec2& b, double reach) const {
  // The segment widened by `reach` on every side, in cells, and a cell's rounding around it.
  const double r = reach / killCell_, length = (b - a).norm() / killCell_;
  return (length + 2.0 * r + 2.0) * (2.0 * r + 2.0);
}

double ThreatIndex::radarMargin(const Vec2& a, const Vec2& b) const {
  return leastRadarMargin(a, b, [&](uint32_t i) {
    return killMargin(distancePointSegment(a, b, radarPos_[i]), radarKill_[i]);
  });
}

bool ThreatIndex::lethal(const Polyline& line) const {
  if (line.size() == 1) return lethal(line[0], line[0]);
  for (size_t i = 1; i < line.size(); ++i)
    if (lethal(line[i - 1], line[i])) return true;
  return false;
}

bool flyable(const Rect& battlefield, const ThreatIndex& index, const Polyline& path) {
  const double tol = battlefield.tolerance();
  for (const Vec2& p : path)
    if (!battlefield.contains(p, tol)) return false;
  for (size_t i = 1; i < path.size(); ++i)
    if (index.lethal(path[i - 1], path[i])) return false;
  return true;
}

}  // namespace uav::planner
