#pragma once
/// The viewer's main loop: an X11Window shows what a FigureRenderer draws of a Viewer's world,
/// with the ControlPanel on top; input goes to ImGui and to the key shortcuts.
#include <optional>
#include <string>

#include "scenario/scenario.h"
#include "viewer/control_panel.h"
#include "viewer/viewer.h"

namespace uav::viewer {

/// What `uavsim view` asks for.
struct ViewerLaunch {
  sim::Scenario scenario;
  int width = 1024;        ///< window and figure width, px
  int height = 1024;       ///< window and figure height, px
  ViewerOptions viewer;    ///< speed, playing, layers, HUD, save folder
  double playTo = -1.0;    ///< s: step to this time before the first frame; < 0: start at 0
  int frames = 0;          ///< exit after this many presented frames; 0 = run until closed
  std::string screenshot;  ///< PNG of the window read back from the X server after the
                           ///< last frame (the first, unless `frames` says otherwise); then exit
  bool panel = true;       ///< draw the control panel (false: the figure alone)
  bool panelCollapsed = true;  ///< start with the panel collapsed to its small title bar
  std::string display;         ///< X display name; empty = $DISPLAY
  double fps = 60.0;           ///< upper bound of presented frames per second
};

/// What a session did.
struct ViewerResult {
  int framesPresented = 0;
  std::optional<std::string> screenshot;  ///< the PNG written, when asked
  int screenshotWidth = 0;                ///< px
  int screenshotHeight = 0;               ///< px
  PanelRect panel;                        ///< the panel in the last frame (visible false: none)
  double time = 0.0;                      ///< the world's time at the end, s
};

/// Opens the window and runs until it is closed, q/Escape is pressed, or the frame count or
/// screenshot asked for is done. Throws NoDisplayError when no X display is available,
/// X11Error when the server refuses something, std::runtime_error when the renderer cannot
/// start or the screenshot cannot be written.
ViewerResult runViewer(const ViewerLaunch& launch);

}  // namespace uav::viewer
