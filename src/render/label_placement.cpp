#include "render/label_placement.h"

#include <algorithm>
#include <cmath>

namespace uav::render {
namespace {

/// Taken boxes, bucketed by the cells of a square grid over the plot that they (with their gap)
/// touch: a query looks only at the buckets under its box.
class TakenBoxes {
 public:
  explicit TakenBoxes(const PixelRect& area) : area_(area) {
    cols_ = std::max(1, static_cast<int>(std::ceil(area.width() / kCellPx)));
    rows_ = std::max(1, static_cast<int>(std::ceil(area.height() / kCellPx)));
    buckets_.resize(static_cast<size_t>(cols_) * static_cast<size_t>(rows_));
  }

  void add(const LabelObstacle& o) {
    const size_t id = all_.size();
    all_.push_back(o);
    forCells(o.box, o.gapPx, [&](size_t cell) { buckets_[cell].push_back(id); });
  }

  bool clashes(const PixelRect& box) const {
    bool clash = false;
    forCells(box, 0.0f, [&](size_t cell) {
      for (size_t id : buckets_[cell])
        clash = clash || boxesClash(box, all_[id].box, all_[id].gapPx);
    });
    return clash;
  }

 private:
  static constexpr float kCellPx = 32.0f;

  template <typename F>
  void forCells(const PixelRect& b, float gap, F&& f) const {
    auto cell = [&](float v, float origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / kCellPx)), 0, n - 1);
    };
    const int i0 = cell(b.x0 - gap, area_.x0, cols_), i1 = cell(b.x1 + gap, area_.x0, cols_);
    const int j0 = cell(b.y0 - gap, area_.y0, rows_), j1 = cell(b.y1 + gap, area_.y0, rows_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f(static_cast<size_t>(j) * cols_ + static_cast<size_t>(i));
  }

  PixelRect area_;
  int cols_ = 1, rows_ = 1;
  std::vector<LabelObstacle> all_;
  std::vector<std::vector<size_t>> buckets_;
};

}  // namespace

bool boxesClash(const PixelRect& a, const PixelRect& b, float gapPx) {
  return a.x0 < b.x1 + gapPx && b.x0 < a.x1 + gapPx && a.y0 < b.y1 + gapPx && b.y0 < a.y1 + gapPx;
}

std::vector<bool> placeLabels(const std::vector<LabelBox>& labels,
                              const std::vector<LabelObstacle>& obstacles, const PixelRect& area,
                              size_t maxIfRoom) {
  std::vector<bool> drawn(labels.size(), false);
  TakenBoxes taken(area);
  for (const LabelObstacle& o : obstacles) taken.add(o);
  for (size_t i = 0; i < labels.size(); ++i) {
    if (!labels[i].ifRoom) {
      drawn[i] = true;
      taken.add({labels[i].box, kLabelGapPx});
    }
  }
  size_t placed = 0;
  for (size_t i = 0; i < labels.size() && placed < maxIfRoom; ++i) {
    if (!labels[i].ifRoom) continue;
    const PixelRect& b = labels[i].box;
    if (b.x0 < area.x0 || b.y0 < area.y0 || b.x1 > area.x1 || b.y1 > area.y1) continue;
    if (taken.clashes(b)) continue;
    drawn[i] = true;
    taken.add({b, kLabelGapPx});
    ++placed;
  }
  return drawn;
}

}  // namespace uav::render
