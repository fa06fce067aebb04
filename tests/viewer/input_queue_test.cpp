// InputQueue: events to one UiInput per frame, at most one change per key and button.
#include "viewer/input_queue.h"

#include <gtest/gtest.h>

namespace uav::viewer {
namespace {

using render::UiKey;

InputEvent key(UiKey k, bool down, Modifiers m = {}) {
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = k;
  e.down = down;
  e.mods = m;
  return e;
}

InputEvent text(const std::string& t) {
  InputEvent e;
  e.kind = InputEvent::Kind::Text;
  e.text = t;
  return e;
}

InputEvent button(bool down, float x, float y) {
  InputEvent e;
  e.kind = InputEvent::Kind::Button;
  e.button = 0;
  e.down = down;
  e.x = x;
  e.y = y;
  return e;
}

InputEvent pointer(float x, float y) {
  InputEvent e;
  e.kind = InputEvent::Kind::Pointer;
  e.x = x;
  e.y = y;
  return e;
}

TEST(InputQueue, EmptyGivesTheHeldState) {
  InputQueue q;
  render::UiInput in = q.take();
  EXPECT_FALSE(in.mouseInside);
  EXPECT_TRUE(in.keysPressed.empty());
  q.push(key(UiKey::Tab, true));
  q.take();
  in = q.take();
  EXPECT_TRUE(in.keyDown(UiKey::Tab));  // still held
  EXPECT_TRUE(in.keysPressed.empty());  // but not pressed again
}

TEST(InputQueue, RepeatedKeysAreOneFrameEach) {
  InputQueue q;
  // Three Backspaces typed faster than the frame rate: three frames with it down, apart.
  for (int i = 0; i < 3; ++i) {
    q.push(key(UiKey::Backspace, true));
    q.push(key(UiKey::Backspace, false));
  }
  int downs = 0, frames = 0;
  while (q.pending() && frames < 20) {
    const render::UiInput in = q.take();
    ++frames;
    downs += in.keyDown(UiKey::Backspace) ? 1 : 0;
    EXPECT_LE(in.keysPressed.size(), 1u);
  }
  EXPECT_EQ(downs, 3);
  EXPECT_EQ(frames, 6);
  EXPECT_FALSE(q.take().keyDown(UiKey::Backspace));
}

TEST(InputQueue, TextStaysInOrderWithEditingKeys) {
  InputQueue q;
  q.push(text("1"));
  q.push(text("2"));
  q.push(key(UiKey::Backspace, true));
  q.push(key(UiKey::Backspace, false));
  q.push(text("3"));
  render::UiInput a = q.take();
  EXPECT_EQ(a.text, "12");
  EXPECT_FALSE(a.keyDown(UiKey::Backspace));
  render::UiInput b = q.take();
  EXPECT_EQ(b.text, "");
  EXPECT_TRUE(b.keyDown(UiKey::Backspace));
  render::UiInput c = q.take();
  EXPECT_FALSE(c.keyDown(UiKey::Backspace));
  EXPECT_EQ(c.text, "3");
  EXPECT_FALSE(q.pending());
}

TEST(InputQueue, AQuickClickIsDownForOneFrameAtItsPlace) {
  InputQueue q;
  q.push(pointer(10, 10));
  q.push(button(true, 50, 60));
  q.push(button(false, 50, 60));
  q.push(pointer(200, 200));
  render::UiInput a = q.take();
  EXPECT_TRUE(a.mouseDown[0]);
  EXPECT_EQ(a.mouseXPx, 50.0f);
  EXPECT_EQ(a.mouseYPx, 60.0f);
  EXPECT_TRUE(a.mouseInside);
  render::UiInput b = q.take();
  EXPECT_FALSE(b.mouseDown[0]);
  EXPECT_EQ(b.mouseXPx, 50.0f);  // the release, where it happened
  render::UiInput c = q.take();
  EXPECT_EQ(c.mouseXPx, 200.0f);
  EXPECT_FALSE(q.pending());
}

TEST(InputQueue, CtrlStaysForTheKeyItModifies) {
  InputQueue q;
  const Modifiers ctrl{.ctrl = true};
  InputEvent press;
  press.kind = InputEvent::Kind::Modifiers;
  press.mods = ctrl;
  q.push(press);
  q.push(key(UiKey::A, true, ctrl));
  q.push(key(UiKey::A, false, ctrl));
  InputEvent release;
  release.kind = InputEvent::Kind::Modifiers;
  q.push(release);
  render::UiInput a = q.take();
  EXPECT_TRUE(a.ctrl);
  EXPECT_TRUE(a.keyDown(UiKey::A));
  render::UiInput b = q.take();
  EXPECT_FALSE(b.keyDown(UiKey::A));
  EXPECT_FALSE(b.ctrl);
}

TEST(InputQueue, WheelAddsUpAndFocusLossReleasesEverything) {
  InputQueue q;
  InputEvent w;
  w.kind = InputEvent::Kind::Wheel;
  w.wheel = 1.0f;
  q.push(w);
  q.push(w);
  q.push(key(UiKey::Delete, true));
  q.push(button(true, 5, 5));
  EXPECT_EQ(q.take().wheel, 2.0f);
  InputEvent lost;
  lost.kind = InputEvent::Kind::ReleaseAll;
  q.push(lost);
  const render::UiInput in = q.take();
  EXPECT_FALSE(in.keyDown(UiKey::Delete));
  EXPECT_FALSE(in.mouseDown[0]);
  EXPECT_EQ(in.wheel, 0.0f);
}

}  // namespace
}  // namespace uav::viewer
