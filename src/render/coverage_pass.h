#pragma once

#include "render/color.h"
#include "render/coverage_raster.h"
#include "render/gl_program.h"

namespace uav::render {

/// Composites a CoverageRaster: one quad over its pixels, the colour blended by the raster's
/// alpha (texel = pixel, no filtering), so the whole layer is blended once. Writes RGB only.
/// Needs a current GL context.
class CoveragePass {
 public:
  CoveragePass();
  ~CoveragePass();
  CoveragePass(const CoveragePass&) = delete;
  CoveragePass& operator=(const CoveragePass&) = delete;

  /// Blends `color` (its alpha is ignored: `alpha` already holds coverage x alpha) over the
  /// raster's pixels, `alpha` being raster.alpha8(...). The caller sets the scissor.
  void draw(const CoverageRaster& raster, const std::vector<std::uint8_t>& alpha,
            const Color& color, int viewportW, int viewportH);

 private:
  GlProgram program_;
  UnitQuad quad_;
  GLuint texture_ = 0;
  GLint viewportUniform_ = -1, rectUniform_ = -1, colorUniform_ = -1, alphaUniform_ = -1;
};

}  // namespace uav::render
