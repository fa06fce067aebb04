#pragma once
/// A plain X11 top-level window that shows RGB images (an XImage blit, no GL on the X side) and
/// collects the pointer and keyboard for a Dear ImGui panel. The images come from OSMesa: the
/// process has one GL implementation, and X only sees pixels.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/image.h"
#include "render/ui_input.h"

namespace uav::viewer {

/// No X display could be opened: DISPLAY is unset, or the server does not answer.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Something the X server refused (a visual we cannot draw to, a failed read-back).
class X11Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One top-level window on the default screen. Not thread-safe; use it from one thread.
class X11Window {
 public:
  /// Opens the display named by $DISPLAY (or `display` when not empty), creates a window of
  /// width x height px titled `title` at the screen's top-left, maps it and waits until it is
  /// shown. Throws NoDisplayError when no display can be opened, X11Error when the default
  /// visual is not TrueColor.
  X11Window(const std::string& title, int width, int height, const std::string& display = {});
  ~X11Window();
  X11Window(const X11Window&) = delete;
  X11Window& operator=(const X11Window&) = delete;

  /// Handles every event already queued, without blocking: input goes into the pending
  /// UiInput, resizes and close requests into the state below, Expose repaints the last image.
  void pollEvents();
  /// Waits until an event arrives or `timeoutSeconds` pass (s, >= 0); then call pollEvents().
  void waitForEvents(double timeoutSeconds);

  /// Blits `image` at the window's top-left (px); parts of the window it does not cover are
  /// white. Kept for repainting on Expose. Flushes, and waits until the server has drawn it.
  void present(const render::Image& image);
  /// The window's pixels as the X server holds them (XGetImage), `width` x `height` px from the
  /// top-left, as RGB8. Throws X11Error when the area cannot be read (off screen, unmapped).
  render::Image readBack(int width, int height) const;

  /// The next frame's input (pointer, buttons, wheel, keys, text) from the events received, at
  /// most one change per key and button (InputQueue); delta time is left for the caller.
  render::UiInput takeInput();

  int width() const { return width_; }    ///< current window width, px (after resizes)
  int height() const { return height_; }  ///< current window height, px
  /// True once the window manager asked to close the window (WM_DELETE_WINDOW).
  bool closeRequested() const { return closeRequested_; }
  /// True when an event (input, expose, resize) arrived since the last takeInput(), or input
  /// is still queued for the next frames.
  bool hadEvents() const;
  /// Bits per channel of the visual: 8 for the usual 24-bit TrueColor, where a read-back
  /// equals the presented image exactly.
  int bitsPerChannel() const;
  /// Name of the display in use, e.g. ":99".
  std::string displayName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
  bool closeRequested_ = false;
  bool hadEvents_ = false;
};

}  // namespace uav::viewer
