#include "render/coverage_raster.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace uav::render {
namespace {

// The first and last pixel whose centre (i + 0.5) lies strictly inside (from, to): a shape
// covers nothing at pixel centres a reach or more away.
int firstPixel(float from) {
  return static_cast<int>(std::floor(from - 0.5f)) + 1;
}
int lastPixel(float to) {
  return static_cast<int>(std::ceil(to - 0.5f)) - 1;
}

constexpr int kTile = 32;  ///< px: a tile row of a 1024 px raster is 128 KB, in the cache

}  // namespace

CoverageRaster::CoverageRaster(int x0, int y0, int width, int height) {
  reset(x0, y0, width, height);
}

void CoverageRaster::reset(int x0, int y0, int width, int height) {
  x0_ = x0;
  y0_ = y0;
  width_ = std::max(width, 0);
  height_ = std::max(height, 0);
  coverage_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), 0.0f);
}

/// Draws every shape, tile by tile. Shapes come in any order (a Voronoi diagram's, or random)
/// and each touches a few pixels of a raster of megabytes: drawn in that order, nearly every one
/// misses the cache. So each shape is copied under the 32 px tile its first pixel falls in, once
/// per tile row it spans (with its rows clipped to that tile row), the copies counting-sorted by
/// tile, and the tile rows split between two threads. A pixel row belongs to one tile row, so
/// to one thread, and max is order-free: the image is the same for any split and order.
template <typename Shape, typename ToEntry, typename Draw>
void CoverageRaster::drawTiled(const std::vector<Shape>& shapes, ToEntry&& toEntry, Draw&& draw) {
  const int tilesX = (width_ + kTile - 1) / kTile, tilesY = (height_ + kTile - 1) / kTile;
  if (shapes.empty() || tilesX == 0 || tilesY == 0) return;
  entries_.clear();
  for (const Shape& shape : shapes) {
    TileEntry e = toEntry(shape);  // shape and bounds, clipped to the raster
    if (e.i0 > e.i1 || e.j0 > e.j1) continue;
    const int j0 = e.j0, j1 = e.j1;
    for (int ty = j0 / kTile; ty <= j1 / kTile; ++ty) {
      e.j0 = std::max(j0, ty * kTile);
      e.j1 = std::min(j1, ty * kTile + kTile - 1);
      e.tile = static_cast<std::uint32_t>(ty * tilesX + e.i0 / kTile);
      entries_.push_back(e);
    }
  }
  tileStart_.assign(static_cast<size_t>(tilesX) * tilesY + 1, 0);
  for (const TileEntry& e : entries_) ++tileStart_[e.tile + 1];
  for (size_t t = 1; t < tileStart_.size(); ++t) tileStart_[t] += tileStart_[t - 1];
  tileNext_.assign(tileStart_.begin(), tileStart_.end() - 1);
  sorted_.resize(entries_.size());
  for (const TileEntry& e : entries_) sorted_[tileNext_[e.tile]++] = e;
  auto rows = [&](int tyBegin, int tyEnd) {
    for (std::uint32_t k = tileStart_[static_cast<size_t>(tyBegin) * tilesX];
         k < tileStart_[static_cast<size_t>(tyEnd) * tilesX]; ++k)
      draw(sorted_[k]);
  };
  if (sorted_.size() < 2000 || tilesY < 2) {
    rows(0, tilesY);
    return;
  }
  std::thread other([&] { rows(tilesY / 2, tilesY); });
  rows(0, tilesY / 2);
  other.join();
}

void CoverageRaster::addDiscs(const std::vector<DiscInstance>& discs) {
  drawTiled(
      discs,
      [&](const DiscInstance& d) {
        // Pixels whose centre lies within r + 0.5 of the centre (coverage > 0).
        const float r = std::max(d.radius, 0.5f), reach = r + 0.5f;
        return TileEntry{{d.centreX, d.centreY, d.radius, 0.0f},
                         std::max(firstPixel(d.centreX - reach) - x0_, 0),
                         std::min(lastPixel(d.centreX + reach) - x0_, width_ - 1),
                         std::max(firstPixel(d.centreY - reach) - y0_, 0),
                         std::min(lastPixel(d.centreY + reach) - y0_, height_ - 1),
                         0};
      },
      [&](const TileEntry& e) {
        const float cx = e.shape[0], cy = e.shape[1], radius = e.shape[2];
        const float r = std::max(radius, 0.5f);
        const float weight = radius >= 0.5f ? 1.0f : (radius * radius) / (r * r);
        for (int j = e.j0; j <= e.j1; ++j) {
          const float dy = static_cast<float>(j + y0_) + 0.5f - cy;
          float* row = coverage_.data() + static_cast<size_t>(j) * static_cast<size_t>(width_);
          for (int i = e.i0; i <= e.i1; ++i) {
            const float dx = static_cast<float>(i + x0_) + 0.5f - cx;
            const float c =
                std::clamp(r - std::sqrt(dx * dx + dy * dy) + 0.5f, 0.0f, 1.0f) * weight;
            row[i] = std::max(row[i], c);
          }
        }
      });
}

void CoverageRaster::addSegments(const std::vector<SegmentInstance>& segments, float widthPx) {
  const float halfWidth = 0.5f * std::max(widthPx, 1.0f);
  const float reach = halfWidth + 0.5f;  // coverage is 0 from this distance on
  const float reach2 = reach * reach;
  drawTiled(
      segments,
      [&](const SegmentInstance& s) {
        return TileEntry{{s.x0, s.y0, s.x1, s.y1},
                         std::max(firstPixel(std::min(s.x0, s.x1) - reach) - x0_, 0),
                         std::min(lastPixel(std::max(s.x0, s.x1) + reach) - x0_, width_ - 1),
                         std::max(firstPixel(std::min(s.y0, s.y1) - reach) - y0_, 0),
                         std::min(lastPixel(std::max(s.y0, s.y1) + reach) - y0_, height_ - 1),
                         0};
      },
      [&](const TileEntry& e) {
        const float ax = e.shape[0], ay = e.shape[1];
        const float ex = e.shape[2] - ax, ey = e.shape[3] - ay;
        const float length2 = ex * ex + ey * ey;
        const float inverse = length2 > 0.0f ? 1.0f / length2 : 0.0f;
        // The unit normal: a row meets the strip within `reach` of the segment's line in one run
        // of pixels, so a long diagonal edge is not walked over its whole bounding box.
        const float length = std::sqrt(length2);
        const float nx = length > 0.0f ? -ey / length : 0.0f;
        const float ny = length > 0.0f ? ex / length : 0.0f;
        for (int j = e.j0; j <= e.j1; ++j) {
          const float py = static_cast<float>(j + y0_) + 0.5f - ay;
          int i0 = e.i0, i1 = e.i1;
          if (std::abs(nx) > 1e-3f) {
            const float xa = (-reach - ny * py) / nx, xb = (reach - ny * py) / nx;
            i0 = std::max(i0, firstPixel(ax + std::min(xa, xb)) - x0_);
            i1 = std::min(i1, lastPixel(ax + std::max(xa, xb)) - x0_);
          }
          float* row = coverage_.data() + static_cast<size_t>(j) * static_cast<size_t>(width_);
          for (int i = i0; i <= i1; ++i) {
            const float px = static_cast<float>(i + x0_) + 0.5f - ax;
            // Distance to the segment: the capsule of the line shader.
            const float t = std::clamp((px * ex + py * ey) * inverse, 0.0f, 1.0f);
            const float dx = px - t * ex, dy = py - t * ey;
            const float d2 = dx * dx + dy * dy;
            if (d2 >= reach2) continue;
            const float c = std::min(halfWidth - std::sqrt(d2) + 0.5f, 1.0f);
            row[i] = std::max(row[i], c);
          }
        }
      });
}

void CoverageRaster::alpha8(float alpha, std::vector<std::uint8_t>& out) const {
  out.resize(coverage_.size());
  const float scale = std::clamp(alpha, 0.0f, 1.0f) * 255.0f;
  for (size_t k = 0; k < coverage_.size(); ++k)
    out[k] = static_cast<std::uint8_t>(coverage_[k] * scale + 0.5f);  // coverage in [0, 1]
}

}  // namespace uav::render
