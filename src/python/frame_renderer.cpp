#include "python/frame_renderer.h"

#include <mutex>

#include "python/interruptible.h"
#include "render/figure_renderer.h"

namespace uav::python {
namespace {

std::mutex& figureRendererLock() {
  static auto* lock = new std::mutex;  // never destroyed: a frame may end after exit began
  return *lock;
}

}  // namespace

struct FrameRenderer::Slot {
  std::unique_ptr<render::FigureRenderer> renderer;
  ~Slot() {
    const std::lock_guard<std::mutex> lock(figureRendererLock());
    renderer.reset();
  }
};

FrameRenderer::FrameRenderer() : slot_(std::make_shared<Slot>()) {}

render::Image FrameRenderer::render(std::shared_ptr<const render::Scene> scene, int width,
                                    int height) {
  return runInterruptibly<render::Image>([slot = slot_, scene = std::move(scene), width, height] {
    const std::lock_guard<std::mutex> lock(figureRendererLock());
    std::unique_ptr<render::FigureRenderer>& r = slot->renderer;
    if (!r || r->width() != width || r->height() != height) {
      r.reset();
      r = std::make_unique<render::FigureRenderer>(width, height);
    }
    return r->render(*scene);
  });
}

}  // namespace uav::python
