#pragma once

#include "render/gl_program.h"
#include "render/plot_layout.h"
#include "render/scene.h"

namespace uav::render {

/// Draws a HeatMap: its cells as a float texture (linear filtering between cell centres) looked
/// up in the magma table per fragment, so the colour, not the value, is what is never
/// interpolated wrongly; and the colour bar's gradient with the same table. Opaque; writes RGB
/// only (the line pass's alpha scratch stays 0). Needs a current GL context.
class HeatPass {
 public:
  HeatPass();
  ~HeatPass();
  HeatPass(const HeatPass&) = delete;
  HeatPass& operator=(const HeatPass&) = delete;

  /// Draws `heat` stretched over `extentPx` (its extentKm in pixels). The caller sets the
  /// scissor (the plot area).
  void drawMap(const HeatMap& heat, const PixelRect& extentPx, int viewportW, int viewportH);
  /// Draws the colour map from bottom (low) to top (high) over `bar`.
  void drawBar(const PixelRect& bar, int viewportW, int viewportH);

 private:
  void drawRect(const PixelRect& rect, int mode, float low, float high, int viewportW,
                int viewportH);

  GlProgram program_;
  UnitQuad quad_;
  GLuint values_ = 0;    ///< R32F, the heat map's cells
  GLuint colormap_ = 0;  ///< RGBA8, kColormapSize x 1
  GLint viewportUniform_ = -1, rectUniform_ = -1, modeUniform_ = -1, rangeUniform_ = -1;
  GLint valuesUniform_ = -1, colormapUniform_ = -1;
};

}  // namespace uav::render
