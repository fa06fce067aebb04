#include "render/figure_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/circle_pass.h"
#include "render/draw_items.h"
#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/imgui_layer.h"
#include "render/legend_layout.h"
#include "render/line_pass.h"
#include "render/marker_pass.h"
#include "render/overlay.h"
#include "render/plot_layout.h"

namespace uav::render {
namespace {

float autoFontPx(int width, int height) {
  return std::round(10.0f + 6.0f * static_cast<float>(std::min(width, height)) / 1024.0f);
}

void setScissor(const PixelRect& r, int viewportH) {
  const int x0 = static_cast<int>(std::floor(r.x0));
  const int y0 = static_cast<int>(std::floor(r.y0));
  const int x1 = static_cast<int>(std::ceil(r.x1));
  const int y1 = static_cast<int>(std::ceil(r.y1));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, viewportH - y1, std::max(x1 - x0, 0), std::max(y1 - y0, 0));
}

// Grid lines on the tick positions, on pixel centres so 1 px lines are crisp.
LineBatch gridBatch(const Scene& scene, const PlotLayout& layout) {
  LineBatch batch;
  batch.color = palette::grid;
  batch.widthPx = 1.0f;
  const PixelRect& a = layout.plotArea;
  const double step = tickStepFor(scene.view, scene.axes);
  for (double t : tickPositions(scene.view.xMinKm, scene.view.xMaxKm, step)) {
    const float x = std::floor(layout.transform.toPixel(PointKm(t, scene.view.yMinKm)).x) + 0.5f;
    appendPolyline(batch, {PixelPoint{x, a.y0}, PixelPoint{x, a.y1}}, a);
  }
  for (double t : tickPositions(scene.view.yMinKm, scene.view.yMaxKm, step)) {
    const float y = std::floor(layout.transform.toPixel(PointKm(scene.view.xMinKm, t)).y) + 0.5f;
    appendPolyline(batch, {PixelPoint{a.x0, y}, PixelPoint{a.x1, y}}, a);
  }
  return batch;
}

}  // namespace

struct FigureRenderer::Impl {
  Impl(int width, int height, const RenderOptions& options)
      : context(createOffscreenContext(width, height)),
        fontPx(options.fontPx > 0.0f ? options.fontPx : autoFontPx(width, height)),
        // The context is current before the ImGui layer and the passes create GL objects.
        gui((context->makeCurrent(), options.fontPath), fontPx, std::round(1.25f * fontPx), width,
            height) {}

  std::unique_ptr<GlContext> context;
  float fontPx;
  ImGuiLayer gui;
  CirclePass circles;
  LinePass lines;
  MarkerPass markers;
};

FigureRenderer::FigureRenderer(int width, int height, RenderOptions options)
    : impl_(std::make_unique<Impl>(width, height, options)) {
  checkGl("FigureRenderer setup");
}

FigureRenderer::~FigureRenderer() {
  if (impl_) impl_->context->makeCurrent();  // GL objects are freed on this context
}

FigureRenderer::FigureRenderer(FigureRenderer&&) noexcept = default;
FigureRenderer& FigureRenderer::operator=(FigureRenderer&&) noexcept = default;

int FigureRenderer::width() const {
  return impl_->context->width();
}
int FigureRenderer::height() const {
  return impl_->context->height();
}
float FigureRenderer::fontPx() const {
  return impl_->fontPx;
}
std::string FigureRenderer::glDescription() const {
  return impl_->context->description();
}

PlotLayout FigureRenderer::layoutFor(const Scene& scene) const {
  const Impl& r = *impl_;
  const OverlayFonts fonts{r.gui.bodyFont(), r.gui.titleFont(), r.gui.bodyPx(), r.gui.titlePx()};
  LayoutMetrics metrics;
  metrics.fontPx = fonts.bodyPx;
  metrics.titlePx = fonts.titlePx;
  metrics.titleHeightPx = titleHeight(fonts, scene.title);
  if (scene.axes.show) {
    const double step = tickStepFor(scene.view, scene.axes);
    for (double t : tickPositions(scene.view.yMinKm, scene.view.yMaxKm, step)) {
      metrics.maxYTickLabelWidthPx = std::max(
          metrics.maxYTickLabelWidthPx, textWidth(fonts.body, fonts.bodyPx, formatTick(t, step)));
    }
  }
  return computeLayout(r.context->width(), r.context->height(), scene, metrics);
}

Image FigureRenderer::render(const Scene& scene) {
  return renderFrame(scene, nullptr, nullptr);
}

Image FigureRenderer::render(const Scene& scene, const UiInput& input,
                             const std::function<void()>& drawUi) {
  return renderFrame(scene, &input, &drawUi);
}

Image FigureRenderer::renderFrame(const Scene& scene, const UiInput* input,
                                  const std::function<void()>* drawUi) {
  Impl& r = *impl_;
  r.context->makeCurrent();
  const int w = r.context->width();
  const int h = r.context->height();
  if (input != nullptr) {
    r.gui.beginFrame(*input);
  } else {
    r.gui.beginFrame();
  }
  const OverlayFonts fonts{r.gui.bodyFont(), r.gui.titleFont(), r.gui.bodyPx(), r.gui.titlePx()};

  const PlotLayout layout = layoutFor(scene);

  // Plot content: GL, clipped to the axes box.
  glViewport(0, 0, w, h);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Alpha is the line pass's scratch channel: 0 everywhere, and nothing else writes it.
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  setScissor(layout.plotArea, h);
  if (scene.axes.show && scene.axes.showGrid) {
    r.lines.draw({gridBatch(scene, layout)}, layout.plotArea, w, h);
  }
  const SceneGeometry geometry = buildSceneGeometry(scene, layout.transform);
  r.circles.draw(geometry.circles, w, h);
  r.lines.draw(geometry.lineBatches, layout.plotArea, w, h);
  setScissor(layout.plotArea, h);
  r.markers.draw(geometry.markers, w, h);
  glDisable(GL_SCISSOR_TEST);

  // Overlay: labels, axes, legend box, title on ImGui's canvas list; the HUD is a window.
  ImDrawList* canvas = r.gui.canvas();
  drawLabels(canvas, fonts, scene, layout.transform);
  drawAxes(canvas, fonts, scene, layout);
  const LegendLayout legend = layoutLegend(
      scene.legend, layout.plotArea, fonts.bodyPx,
      [&](const std::string& text) { return textWidth(fonts.body, fonts.bodyPx, text); });
  drawLegendBox(canvas, fonts, scene.legend, legend);
  drawTitle(canvas, fonts, scene.title, layout.plotArea);
  drawHud(fonts, scene.hud, layout.plotArea);
  // The caller's widgets: windows after the HUD, so they are drawn over everything.
  if (drawUi != nullptr && *drawUi) {
    try {
      (*drawUi)();
    } catch (...) {
      r.gui.endFrame();  // close the ImGui frame, so the renderer stays usable
      throw;
    }
  }
  r.gui.endFrame();

  r.gui.renderCanvas();
  if (legend.visible) {
    // Legend samples with the same passes as the plot, so they look the same.
    const SceneGeometry samples = legendSampleGeometry(scene.legend, legend);
    setScissor(legend.box, h);
    r.lines.draw(samples.lineBatches, legend.box, w, h);
    r.markers.draw(samples.markers, w, h);
    glDisable(GL_SCISSOR_TEST);
  }
  r.gui.renderWindows();
  checkGl("FigureRenderer::render");
  return r.context->readPixels();
}

}  // namespace uav::render
