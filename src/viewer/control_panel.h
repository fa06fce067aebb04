#pragma once
/// The viewer's Dear ImGui control panel: status, playback, time, k, a team's UAVs (follow one,
/// show one), layers, HUD, save PNG.
/// Issues ImGui calls only; it runs inside FigureRenderer::render(scene, input, drawUi), where
/// the renderer's ImGui context is current, and draws over the figure.
#include <string>
#include <vector>

#include "viewer/viewer.h"

namespace uav::viewer {

/// Where the panel was drawn in the last frame, px from the image's top-left.
struct PanelRect {
  float x = 0.0f;
  float y = 0.0f;
  float width = 0.0f;
  float height = 0.0f;
  bool visible = false;  ///< false before the first frame it was drawn in, or when hidden
};

/// Where one of a team's UAVs is in the panel's table in the last frame, px from the image's
/// top-left: its row (its id in its colour to its last check box) and its two check boxes.
struct UavRowRect {
  PanelRect row;
  PanelRect follow;  ///< "follow": keep the view centred on it
  PanelRect only;    ///< "only": draw it alone
};

/// Measured cost of the viewer's frames, for the status lines (live, not deterministic).
struct FrameStats {
  double frameMs = 0.0;   ///< whole frame: events, stepping, scene, render, present, ms
  double renderMs = 0.0;  ///< FigureRenderer::render alone, ms
};

class ControlPanel {
 public:
  /// `collapsed`: start with only the small "Controls" title bar shown (the figure stays fully
  /// visible); clicking it, or its arrow, opens the panel.
  explicit ControlPanel(bool collapsed = true) : collapsed_(collapsed) {}

  /// Draws the panel for `viewer` (call from the renderer's drawUi). Sliders, checkboxes and
  /// "jump" change the viewer at once; buttons that need the renderer or the window (save PNG,
  /// quit) and the playback buttons are queued: see takeCommands().
  void draw(Viewer& viewer, const FrameStats& stats);

  /// Commands from buttons pressed in the last draw(), in order; clears them. The caller runs
  /// them after the frame (Viewer::apply), outside the renderer.
  std::vector<Command> takeCommands();

  /// The panel's rectangle in the last frame (title bar only when collapsed).
  const PanelRect& rect() const { return rect_; }
  /// A team's UAVs as the last frame showed them, in the team's order (empty for a lone UAV,
  /// or with the panel or its "UAVs" section collapsed).
  const std::vector<UavRowRect>& uavRows() const { return uavRows_; }
  /// A text field has the keyboard: key shortcuts should not fire.
  bool wantsTextInput() const { return wantsTextInput_; }

 private:
  bool collapsed_ = true;  ///< as of the last frame (the window is narrower when collapsed)
  PanelRect rect_;
  std::vector<UavRowRect> uavRows_;
  bool wantsTextInput_ = false;
  std::vector<Command> commands_;
  float scrubTime_ = 0.0f;   ///< s, the time slider's value while it is dragged
  float editK_ = 0.5f;       ///< the k slider's value while it is dragged
  double jumpTarget_ = 0.0;  ///< s, the "jump to" field
};

}  // namespace uav::viewer
