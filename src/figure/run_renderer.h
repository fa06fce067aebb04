#pragma once
/// The headless outputs of a run: figure.png, leg-N.png, frames and video, drawn while the
/// world is stepped. Frames are encoded on worker threads while the next is drawn.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "figure/mission_scene.h"
#include "render/async_png_writer.h"
#include "render/figure_renderer.h"
#include "render/video_writer.h"

namespace uav::figure {

struct RunRenderOptions {
  int width = 1024;            ///< px
  int height = 1024;           ///< px
  FigureOptions figure;        ///< layers, HUD
  bool figures = true;         ///< figure.png and leg-N.png at the end
  bool frames = false;         ///< DIR/frames/frame-NNNNN.png
  int frameEvery = 50;         ///< steps between frames (the first and last step always)
  double frameInterval = 0.0;  ///< s between frames; > 0 replaces frameEvery
  std::string video;           ///< .mp4 or .gif; empty = none
  int fps = 30;
  bool progress = false;  ///< a progress line on stderr
};

/// What a frame shows: the world's time, step count and name, and how to draw it (a lone UAV's
/// world or a team's).
struct FrameSource {
  double time = 0.0;
  size_t steps = 0;
  std::string name;
  std::function<render::Scene(const FigureOptions&)> scene;
};

/// Watches a world being stepped and renders what the options ask for into an output folder.
class RunRenderer {
 public:
  /// Creates the renderer (OSMesa context, fonts) and, when asked, the frames folder and the
  /// ffmpeg pipe. Throws std::runtime_error with the cause when any of them cannot be made.
  RunRenderer(const std::string& outDir, RunRenderOptions options, double timeLimit, double dt);
  ~RunRenderer();

  /// Call after every World::step (and once before the first, for the frame at t = 0).
  void afterStep(const sim::World& world);
  /// The same for any world (a team's): frames and video only.
  void afterStep(const FrameSource& source);
  /// The last frame and the video closed, for any world; returns the number of frames. The
  /// figures are the caller's. Throws as finish().
  size_t finishFrames(const FrameSource& source);
  /// Writes the figures, the last frame, closes the video; returns the number of frames.
  /// Throws std::runtime_error when a PNG or the video could not be written.
  size_t finish(const sim::World& world);

  size_t framesRendered() const { return frames_; }

 private:
  bool wantFrame(const FrameSource& source) const;
  void frame(const FrameSource& source);
  void progressLine(const FrameSource& source, bool last);
  /// Waits for the PNGs and closes the video.
  void closeOutputs(const FrameSource& source);

  std::string outDir_;
  RunRenderOptions options_;
  double timeLimit_;
  double dt_;
  render::FigureRenderer renderer_;
  render::AsyncPngWriter pngs_;
  std::unique_ptr<render::VideoWriter> video_;
  size_t frames_ = 0;
  double lastFrameTime_ = -1.0;
  size_t lastFrameStep_ = 0;
};

}  // namespace uav::figure
