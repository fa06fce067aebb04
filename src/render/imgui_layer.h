#pragma once

#include <string>

struct ImDrawList;
struct ImFont;
struct ImGuiContext;

namespace uav::render {

struct UiInput;

/// Dear ImGui on an offscreen GL context, headless: the "platform" is a display size and a
/// fixed delta time, the renderer is the OpenGL3 backend compiled from Debian's sources.
/// Owns one ImGui context with the figure's fonts. The GL context must be current for the
/// whole lifetime (construction included). Not thread-safe (ImGui's current context is global).
class ImGuiLayer {
 public:
  /// Loads `fontPath` (a TTF) at `bodyPx` and `titlePx` pixel heights. Throws
  /// std::runtime_error naming the path when the font is missing or unreadable, or when the GL
  /// backend fails to start. Renders one warm-up frame.
  ImGuiLayer(const std::string& fontPath, float bodyPx, float titlePx, int widthPx, int heightPx);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Starts a frame: display size, fixed delta time, no mouse, no keys.
  void beginFrame();
  /// Starts an interactive frame: display size, and the mouse, keys, text and delta time of
  /// `input`. Windows drawn in it may react (hover, clicks, typing) and keep state between
  /// interactive frames; a headless frame (beginFrame()) in between draws as if none had been.
  void beginFrame(const UiInput& input);
  /// The list drawn under all windows: labels, axes, legend box, title go here.
  ImDrawList* canvas() const;
  /// Ends the frame (ImGui::Render). Call once after all drawing calls of the frame.
  void endFrame();
  /// Renders the canvas list (everything before the windows) into the bound framebuffer.
  void renderCanvas();
  /// Renders the windows (HUD) and anything on the foreground list.
  void renderWindows();

  ImFont* bodyFont() const { return body_; }
  ImFont* titleFont() const { return title_; }
  float bodyPx() const { return bodyPx_; }
  float titlePx() const { return titlePx_; }

 private:
  void renderLists(bool canvasPart);

  ImGuiContext* context_ = nullptr;
  ImFont* body_ = nullptr;
  ImFont* title_ = nullptr;
  float bodyPx_ = 13.0f;
  float titlePx_ = 16.0f;
  int width_ = 0;
  int height_ = 0;
  bool backendReady_ = false;
};

}  // namespace uav::render
