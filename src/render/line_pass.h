#pragma once

#include <vector>

#include "render/draw_items.h"
#include "render/gl_program.h"

namespace uav::render {

/// Draws thick anti-aliased polylines. Each segment is a screen-space quad whose coverage comes
/// from the distance to the segment (round joins and caps), with dashes and dots from the arc
/// length. A batch is drawn in two steps so overlapping segments never blend twice:
///   1. coverage: max-blend each segment's coverage into the framebuffer's alpha channel (used
///      as scratch; the renderer outputs RGB only);
///   2. composite: the same quads again blend the batch colour by that coverage and set alpha
///      back to 0, so each pixel is blended once.
/// Invariant the caller keeps: the framebuffer's alpha is 0 wherever lines may go (clear with
/// alpha 0 and draw everything else with alpha writes masked). draw() leaves the colour mask at
/// (RGB on, alpha off). Needs a current GL context.
class LinePass {
 public:
  LinePass();
  /// Draws `batches` in order over the bound framebuffer (viewport `viewportW` x `viewportH`
  /// px), limited to `clip`. Leaves the scissor test enabled with `clip` as the box.
  /// Cost: two instanced draws per batch, no clears, no framebuffer switches.
  void draw(const std::vector<LineBatch>& batches, const PixelRect& clip, int viewportW,
            int viewportH);

 private:
  GlProgram coverage_;
  GlProgram composite_;
  InstancedQuad segments_;
  GLint coverageViewport_ = -1;
  GLint coverageWidth_ = -1;
  GLint coveragePattern_ = -1;
  GLint coverageAlpha_ = -1;
  GLint coverageReach_ = -1;
  GLint compositeViewport_ = -1;
  GLint compositeReach_ = -1;
  GLint compositeColor_ = -1;
};

}  // namespace uav::render
