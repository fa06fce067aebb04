#pragma once
/// Input for an interactive frame of FigureRenderer (a control panel drawn with Dear ImGui on top
/// of the figure). Plain data, no window system: whoever owns the window fills it once per frame.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace uav::render {

/// Keys Dear ImGui's widgets use (navigation and editing inside text fields, Ctrl shortcuts).
/// Letters and other typed characters arrive as UiInput::text.
enum class UiKey {
  Tab,
  LeftArrow,
  RightArrow,
  UpArrow,
  DownArrow,
  PageUp,
  PageDown,
  Home,
  End,
  Insert,
  Delete,
  Backspace,
  Space,
  Enter,
  Escape,
  KeypadEnter,
  A,  ///< with Ctrl: select all
  C,  ///< copy
  V,  ///< paste
  X,  ///< cut
  Y,  ///< redo
  Z,  ///< undo
  Count
};

inline constexpr std::size_t kUiKeyCount = static_cast<std::size_t>(UiKey::Count);

/// Mouse buttons, indices into UiInput::mouseDown.
enum class UiMouseButton { Left = 0, Right = 1, Middle = 2 };

/// The state of the pointer and keyboard for one interactive frame, in image pixels.
struct UiInput {
  /// Pointer position, px from the image's top-left corner (x right, y down). Ignored when
  /// mouseInside is false.
  float mouseXPx = 0.0f;
  float mouseYPx = 0.0f;
  bool mouseInside = false;  ///< the pointer is over the image
  /// Buttons (left, right, middle) held during this frame; a button pressed and released since
  /// the previous frame counts as held for this one, so quick clicks are not lost.
  std::array<bool, 3> mouseDown{};
  float wheel = 0.0f;  ///< vertical wheel since the previous frame, notches, + = away from the user
  /// Keys held during this frame (pressed and released since the previous frame counts as held),
  /// indexed by UiKey.
  std::array<bool, kUiKeyCount> keysDown{};
  /// Keys pressed since the previous frame, in order (auto-repeat included), for shortcuts.
  std::vector<UiKey> keysPressed;
  bool ctrl = false;
  bool shift = false;
  bool alt = false;
  bool super = false;
  std::string text;  ///< UTF-8 characters typed since the previous frame (no control characters)
  /// Real time since the previous frame, s. Values <= 0 are treated as 1/60 s.
  double deltaSeconds = 1.0 / 60.0;

  bool keyDown(UiKey k) const { return keysDown[static_cast<std::size_t>(k)]; }
  void setKeyDown(UiKey k, bool down) { keysDown[static_cast<std::size_t>(k)] = down; }
};

}  // namespace uav::render
