#pragma once
// The renderer a World draws its frames with, shared safely between threads and interrupted
// calls.
#include <memory>

#include "render/image.h"
#include "render/scene.h"

namespace uav::python {

/// Made at the first frame of a size, kept for the next. Every use of its FigureRenderer (made,
/// drawing, destroyed) holds one process-wide lock: Dear ImGui's current context is global, so
/// two renderers may not draw at once, even for two Worlds in two threads.
class FrameRenderer {
 public:
  FrameRenderer();
  /// Draws `scene` (width x height px) on a thread of its own while this one waits, GIL released
  /// (runInterruptibly): Ctrl-C returns at once, the frame finishing in the background.
  render::Image render(std::shared_ptr<const render::Scene> scene, int width, int height);

 private:
  struct Slot;
  std::shared_ptr<Slot> slot_;  ///< shared with a frame still drawing after an interrupt
};

}  // namespace uav::python
