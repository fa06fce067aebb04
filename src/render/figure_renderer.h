#pragma once

#include <functional>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/plot_layout.h"
#include "render/scene.h"
#include "render/ui_input.h"

namespace uav::render {

/// DejaVu Sans from Debian's fonts-dejavu-core.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Construction options of a FigureRenderer.
struct RenderOptions {
  std::string fontPath = kDefaultFontPath;  ///< TTF for all text
  /// Body text height, px (tick labels, legend, labels, HUD); 0 = from the figure size
  /// (13 px at 512x512, 16 px at 1024x1024). The title is 1.25 times larger.
  float fontPx = 0.0f;
};

/// Turns Scenes into RGB images offscreen (OSMesa, OpenGL 3.3 core, Dear ImGui for text).
/// The GL context, shaders and font atlas are created once, in the constructor; every render()
/// reuses them. The same Scene always gives the same pixels, whatever was rendered before.
/// Not thread-safe; render from one thread at a time (Dear ImGui keeps a global current
/// context, so only one FigureRenderer may be rendering at any moment in the process).
class FigureRenderer {
 public:
  /// A renderer for width x height px images (default 1024x1024). Throws std::runtime_error
  /// with the cause when OSMesa cannot create the context, a shader fails, or the font is
  /// missing.
  explicit FigureRenderer(int width = 1024, int height = 1024, RenderOptions options = {});
  ~FigureRenderer();
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;
  FigureRenderer(FigureRenderer&&) noexcept;
  FigureRenderer& operator=(FigureRenderer&&) noexcept;

  /// Draws `scene` and returns the image (width() x height(), RGB8, rows top-down).
  Image render(const Scene& scene);

  /// An interactive frame: draws `scene` exactly as render(scene) does, then lets `drawUi`
  /// issue Dear ImGui calls (windows, widgets) inside the same ImGui frame, after the HUD, with
  /// `input` (pointer in image px, buttons, wheel, keys, text, delta time) fed to ImGui. The
  /// renderer's ImGui context is current while `drawUi` runs (and only then is it safe to call
  /// ImGui); its windows are drawn over the figure. With an empty `drawUi` the pixels are those of
  /// render(scene). ImGui keeps interaction state (window positions, collapsed state, the active
  /// widget) from one interactive frame to the next; headless render() calls are unaffected by it.
  Image render(const Scene& scene, const UiInput& input, const std::function<void()>& drawUi);

  /// Where render(scene) puts the world: the plot area (axes box, px) and the km -> px map.
  /// For callers that place things by pixel (tests, picking in a viewer).
  PlotLayout layoutFor(const Scene& scene) const;

  int width() const;   ///< px
  int height() const;  ///< px
  /// Body font height in use, px.
  float fontPx() const;
  /// GL renderer and version, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) ...".
  std::string glDescription() const;

 private:
  Image renderFrame(const Scene& scene, const UiInput* input, const std::function<void()>* drawUi);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uav::render
