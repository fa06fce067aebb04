#include "render/figure_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/circle_pass.h"
#include "render/color_bar.h"
#include "render/coverage_pass.h"
#include "render/coverage_raster.h"
#include "render/draw_items.h"
#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/heat_pass.h"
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

// Solid line batches of at least this many segments are covered on the CPU (CoverageRaster):
// past a few thousand, llvmpipe's per-triangle cost makes the instanced quads the slowest part of
// a frame. Paper figures have a few hundred segments at most, and draw as they always did.
constexpr size_t kCpuLineSegments = 4096;

bool coveredOnCpu(const LineBatch& batch) {
  return batch.style == LineStyle::Solid && batch.segments.size() >= kCpuLineSegments;
}

// Clears `raster` over the plot area's whole pixels: where CPU coverage is computed.
void resetOver(CoverageRaster& raster, const PixelRect& area) {
  const int x0 = static_cast<int>(std::floor(area.x0)), y0 = static_cast<int>(std::floor(area.y0));
  raster.reset(x0, y0, static_cast<int>(std::ceil(area.x1)) - x0,
               static_cast<int>(std::ceil(area.y1)) - y0);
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
  HeatPass heat;
  CoveragePass coverage;
  CoverageRaster raster;            // reused by every CPU-covered layer
  std::vector<std::uint8_t> alpha;  // its 8-bit alpha, uploaded by `coverage`
  CirclePass circles;
  LinePass lines;
  MarkerPass markers;

  /// Disc unions are always covered on the CPU, however few their discs: one look at every
  /// count.
  void drawDiscUnions(const std::vector<DiscBatch>& batches, const PixelRect& plotArea, int w,
                      int h) {
    for (const DiscBatch& batch : batches) {
      resetOver(raster, plotArea);
      raster.addDiscs(batch.discs);
      raster.alpha8(batch.fill.a, alpha);
      coverage.draw(raster, alpha, batch.fill, w, h);
    }
  }

  /// Line batches in order: runs of ordinary ones through the line pass, big solid ones
  /// covered on the CPU.
  void drawLines(const std::vector<LineBatch>& batches, const PixelRect& plotArea, int w, int h) {
    if (std::none_of(batches.begin(), batches.end(), coveredOnCpu)) {
      lines.draw(batches, plotArea, w, h);
      return;
    }
    for (size_t i = 0; i < batches.size();) {
      size_t end = i;
      while (end < batches.size() && !coveredOnCpu(batches[end])) ++end;
      if (end > i) {
        lines.draw(std::vector<LineBatch>(batches.begin() + static_cast<long>(i),
                                          batches.begin() + static_cast<long>(end)),
                   plotArea, w, h);
        i = end;
        continue;
      }
      const LineBatch& batch = batches[i++];
      setScissor(plotArea, h);
      resetOver(raster, plotArea);
      raster.addSegments(batch.segments, batch.widthPx);
      raster.alpha8(batch.color.a * std::min(batch.widthPx, 1.0f), alpha);
      coverage.draw(raster, alpha, batch.color, w, h);
    }
  }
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
  metrics.rightReservePx = colorBarReservePx(scene, fonts.bodyPx, [&](const std::string& text) {
    return textWidth(fonts.body, fonts.bodyPx, text);
  });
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
  if (scene.heat) {
    const ViewRect& e = scene.heat->extentKm;
    const PixelPoint p0 = layout.transform.toPixel(PointKm(e.xMinKm, e.yMaxKm));
    const PixelPoint p1 = layout.transform.toPixel(PointKm(e.xMaxKm, e.yMinKm));
    r.heat.drawMap(*scene.heat, PixelRect{p0.x, p0.y, p1.x, p1.y}, w, h);
  }
  if (scene.axes.show && scene.axes.showGrid) {
    r.lines.draw({gridBatch(scene, layout)}, layout.plotArea, w, h);
  }
  const SceneGeometry geometry = buildSceneGeometry(scene, layout.transform);
  r.drawDiscUnions(geometry.discUnions, layout.plotArea, w, h);
  r.circles.draw(geometry.circles, w, h);
  r.drawLines(geometry.lineBatches, layout.plotArea, w, h);
  setScissor(layout.plotArea, h);
  r.markers.draw(geometry.markers, w, h);
  glDisable(GL_SCISSOR_TEST);

  const TextWidthFn measure = [&](const std::string& text) {
    return textWidth(fonts.body, fonts.bodyPx, text);
  };
  ColorBarLayout colorBar;
  if (scene.heat) {
    colorBar = layoutColorBar(*scene.heat, layout.plotArea, fonts.bodyPx, measure);
    r.heat.drawBar(colorBar.bar, w, h);  // in the margin: no scissor
  }

  // Overlay: labels, axes, legend box, title on ImGui's canvas list; the HUD is a window.
  ImDrawList* canvas = r.gui.canvas();
  const LegendLayout legend = layoutLegend(scene.legend, layout.plotArea, fonts.bodyPx, measure);
  // Labels that are drawn only where they fit keep off the legend and the HUD.
  std::vector<PixelRect> overlays;
  if (legend.visible) overlays.push_back(legend.box);
  if (const auto hud = hudBox(fonts, scene.hud, layout.plotArea)) overlays.push_back(*hud);
  drawLabels(canvas, fonts, scene, layout.transform, overlays);
  drawAxes(canvas, fonts, scene, layout);
  if (scene.heat) drawColorBar(canvas, fonts, *scene.heat, colorBar);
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
