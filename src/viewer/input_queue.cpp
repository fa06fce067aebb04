#include "viewer/input_queue.h"

namespace uav::viewer {
namespace {

using render::UiKey;

/// Letter keys matter only with Ctrl (shortcuts in text fields); typed, they are text.
bool isLetter(UiKey k) {
  return k == UiKey::A || k == UiKey::C || k == UiKey::V || k == UiKey::X || k == UiKey::Y ||
         k == UiKey::Z;
}

}  // namespace

render::UiInput InputQueue::take() {
  render::UiInput in;
  std::array<bool, render::kUiKeyCount> keyChanged{};
  std::array<bool, 3> buttonChanged{};
  bool anyButtonChanged = false, anyKeyPressed = false, editingKeyPressed = false;
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    bool stop = false;
    switch (e.kind) {
      case InputEvent::Kind::Pointer:
        // A press is seen where it happened: motion after it waits for the next frame.
        if (anyButtonChanged) {
          stop = true;
          break;
        }
        x_ = e.x;
        y_ = e.y;
        inside_ = true;
        break;
      case InputEvent::Kind::Leave:
        if (anyButtonChanged) {
          stop = true;
          break;
        }
        inside_ = false;
        break;
      case InputEvent::Kind::Button: {
        const auto b = static_cast<size_t>(e.button);
        if (b >= buttons_.size()) break;
        if (buttonChanged[b]) {
          stop = true;
          break;
        }
        x_ = e.x;
        y_ = e.y;
        inside_ = true;
        buttons_[b] = e.down;
        buttonChanged[b] = true;
        anyButtonChanged = true;
        break;
      }
      case InputEvent::Kind::Wheel:
        in.wheel += e.wheel;
        break;
      case InputEvent::Kind::Key: {
        const auto k = static_cast<size_t>(e.key);
        // A second change of the same key, or an editing key after text typed in this frame.
        if (keyChanged[k] || (e.down && !isLetter(e.key) && !in.text.empty())) {
          stop = true;
          break;
        }
        keys_[k] = e.down;
        keyChanged[k] = true;
        if (e.down) {
          in.keysPressed.push_back(e.key);
          anyKeyPressed = true;
          if (!isLetter(e.key)) editingKeyPressed = true;
        }
        break;
      }
      case InputEvent::Kind::Text:
        if (editingKeyPressed) {  // text after Backspace, arrows, ...: next frame, in order
          stop = true;
          break;
        }
        in.text += e.text;
        break;
      case InputEvent::Kind::Modifiers:
        // Ctrl let go after Ctrl+A was pressed: the A frame keeps its Ctrl.
        if (anyKeyPressed) stop = true;
        break;
      case InputEvent::Kind::ReleaseAll:
        buttons_.fill(false);
        keys_.fill(false);
        mods_ = {};
        break;
    }
    if (stop) break;
    if (e.kind != InputEvent::Kind::ReleaseAll) mods_ = e.mods;
    events_.pop_front();
  }
  in.mouseXPx = x_;
  in.mouseYPx = y_;
  in.mouseInside = inside_;
  in.mouseDown = buttons_;
  in.keysDown = keys_;
  in.ctrl = mods_.ctrl;
  in.shift = mods_.shift;
  in.alt = mods_.alt;
  in.super = mods_.super;
  return in;
}

}  // namespace uav::viewer
