#pragma once
// One frame's input of a mouse at (x, y) px with its left button down or up, as the viewer's
// tests feed it to the control panel.
#include "render/ui_input.h"

namespace uav::viewer::testing {

inline render::UiInput mouseAt(float x, float y, bool down = false) {
  render::UiInput in;
  in.mouseXPx = x;
  in.mouseYPx = y;
  in.mouseInside = true;
  in.mouseDown[0] = down;
  in.deltaSeconds = 1.0 / 60.0;
  return in;
}

}  // namespace uav::viewer::testing
