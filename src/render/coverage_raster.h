#pragma once
/// Coverage of many small shapes computed on the CPU, for the layers of dense figures: llvmpipe
/// spends about a microsecond setting up each triangle, so 100,000 kill zones and 300,000
/// Voronoi edges as instanced quads cost a second a frame, while their coverage, computed pixel
/// by pixel with the shaders' formulas, costs tens of milliseconds. The result is one alpha
/// image, composited once (CoveragePass): like the GPU passes, a pixel under several shapes is
/// blended once.
#include <cstdint>
#include <vector>

#include "render/draw_items.h"

namespace uav::render {

/// A coverage image over whole pixels [x0, x0 + width) x [y0, y0 + height) (px, y down): each
/// pixel the largest coverage of any shape at its centre, in [0, 1].
class CoverageRaster {
 public:
  CoverageRaster() = default;
  CoverageRaster(int x0, int y0, int width, int height);
  /// Clears to no coverage over a new rectangle, keeping the memory (a renderer reuses one
  /// raster for every layer of every frame).
  void reset(int x0, int y0, int width, int height);

  /// Discs as the disc-union shader covers them (sub-pixel discs as half-pixel discs of the
  /// same ink).
  void addDiscs(const std::vector<DiscInstance>& discs);
  /// Solid segments of one stroke as the line shader covers them (round caps, drawn at least
  /// 1 px wide).
  void addSegments(const std::vector<SegmentInstance>& segments, float widthPx);

  /// coverage x alpha as 8 bits per pixel (rounded as GL stores a fragment's alpha), rows
  /// top-down, into `out` (resized).
  void alpha8(float alpha, std::vector<std::uint8_t>& out) const;

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  /// A shape (a disc's centre and radius, or a segment's ends) under one tile, with its pixel
  /// bounds clipped to the tile's rows.
  struct TileEntry {
    float shape[4];
    int i0, i1, j0, j1;
    std::uint32_t tile;
  };
  template <typename Shape, typename ToEntry, typename Draw>
  void drawTiled(const std::vector<Shape>& shapes, ToEntry&& toEntry, Draw&& draw);

  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<float> coverage_;  ///< row-major, top row first
  // Scratch kept from one layer to the next: allocating it anew costs page faults every frame.
  std::vector<TileEntry> entries_, sorted_;
  std::vector<std::uint32_t> tileStart_, tileNext_;
};

}  // namespace uav::render
