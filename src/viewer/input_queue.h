#pragma once
/// Turns a stream of pointer and keyboard events into one render::UiInput per frame.
///
/// Dear ImGui 1.86 reads keys and buttons as state (held or not) once per frame, so two presses
/// of a key within one frame would count once, and a press and release in the same frame not at
/// all. The queue therefore hands out at most one change per key and per button in a frame and
/// keeps the rest for the next frames; it also ends a frame before typed text that follows an
/// editing key (or the other way round) and before pointer motion that follows a button change,
/// so ImGui sees them in order and a press where it happened. No window system here.
#include <array>
#include <deque>
#include <string>

#include "render/ui_input.h"

namespace uav::viewer {

/// Modifier keys held, as of just after an event.
struct Modifiers {
  bool ctrl = false;
  bool shift = false;
  bool alt = false;
  bool super = false;
};

struct InputEvent {
  enum class Kind {
    Pointer,     ///< moved to (x, y), or entered the window there
    Leave,       ///< left the window
    Button,      ///< `button` went `down` or up, at (x, y)
    Wheel,       ///< `wheel` notches, + = away from the user
    Key,         ///< `key` went `down` or up (auto-repeat: another down)
    Text,        ///< `text` typed (UTF-8, no control characters)
    Modifiers,   ///< only the modifier keys changed
    ReleaseAll,  ///< focus lost: nothing is held any more
  };
  Kind kind = Kind::Pointer;
  float x = 0.0f;  ///< px from the window's top-left
  float y = 0.0f;  ///< px
  int button = 0;  ///< 0 left, 1 right, 2 middle
  float wheel = 0.0f;
  render::UiKey key = render::UiKey::Tab;
  bool down = false;
  std::string text;
  Modifiers mods;  ///< after the event
};

class InputQueue {
 public:
  void push(InputEvent event) { events_.push_back(std::move(event)); }
  /// Events not handed out yet.
  bool pending() const { return !events_.empty(); }
  /// The next frame's input (see the file comment); delta time is left at its default for the
  /// caller. With nothing queued: the held state, no presses, no text.
  render::UiInput take();

 private:
  std::deque<InputEvent> events_;
  // State after the events handed out so far.
  float x_ = 0.0f, y_ = 0.0f;
  bool inside_ = false;
  std::array<bool, 3> buttons_{};
  std::array<bool, render::kUiKeyCount> keys_{};
  Modifiers mods_;
};

}  // namespace uav::viewer
