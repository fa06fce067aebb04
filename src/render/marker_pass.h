#pragma once

#include <vector>

#include "render/draw_items.h"
#include "render/gl_program.h"

namespace uav::render {

/// Draws markers as one instanced quad each, the shape given by a signed distance function in
/// the fragment shader (anti-aliased fill and outline, any rotation). Needs a current GL context.
class MarkerPass {
 public:
  MarkerPass();
  /// Draws `markers` in order over the bound framebuffer (viewport `viewportW` x `viewportH`
  /// px), blending premultiplied colour. The caller sets the scissor.
  void draw(const std::vector<MarkerInstance>& markers, int viewportW, int viewportH);

 private:
  GlProgram program_;
  InstancedQuad quad_;
  GLint viewportUniform_ = -1;
};

}  // namespace uav::render
