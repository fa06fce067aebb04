#pragma once

#include <vector>

#include "render/draw_items.h"
#include "render/gl_program.h"

namespace uav::render {

/// Draws discs as one instanced quad each; the fill, the outline ring and its dashes are
/// computed per fragment from the distance to the centre (analytic anti-aliasing), so a disc
/// costs 4 vertices however large it is. Needs a current GL context.
class CirclePass {
 public:
  CirclePass();
  /// Draws `circles` in order over the bound framebuffer (viewport `viewportW` x `viewportH`
  /// px), blending premultiplied colour. The caller sets the scissor.
  void draw(const std::vector<CircleInstance>& circles, int viewportW, int viewportH);

 private:
  GlProgram program_;
  InstancedQuad quad_;
  GLint viewportUniform_ = -1;
};

}  // namespace uav::render
