#include "figure/run_renderer.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.h"

namespace uav::figure {

RunRenderer::RunRenderer(const std::string& outDir, RunRenderOptions options, double timeLimit,
                         double dt)
    : outDir_(outDir),
      options_(std::move(options)),
      timeLimit_(timeLimit),
      dt_(dt),
      renderer_(options_.width, options_.height),
      pngs_(2, 4) {
  options_.figure.widthPx = options_.width;
  options_.figure.heightPx = options_.height;
  io::ensureDirectory(outDir_);
  if (options_.frames) io::ensureDirectory(outDir_ + "/frames");
  if (!options_.video.empty()) {
    render::VideoOptions v;
    v.fps = options_.fps;
    video_ =
        std::make_unique<render::VideoWriter>(options_.video, options_.width, options_.height, v);
  }
}

RunRenderer::~RunRenderer() = default;

bool RunRenderer::wantFrame(const sim::World& world) const {
  if (!options_.frames && !video_) return false;
  if (frames_ == 0) return true;
  if (options_.frameInterval > 0.0)
    return world.time() >= lastFrameTime_ + options_.frameInterval - 1e-9;
  return world.steps() >= lastFrameStep_ + static_cast<size_t>(std::max(1, options_.frameEvery));
}

void RunRenderer::frame(const sim::World& world) {
  render::Image image = renderer_.render(missionScene(world, options_.figure));
  if (video_ && !video_->addFrame(image)) {
    throw io::OutputError(options_.video + ": ffmpeg stopped reading frames (" +
                          video_->close().error + ")");
  }
  if (options_.frames) {
    char name[64];
    std::snprintf(name, sizeof name, "/frames/frame-%05zu.png", frames_);
    pngs_.submit(outDir_ + name, std::move(image));
  }
  ++frames_;
  lastFrameTime_ = world.time();
  lastFrameStep_ = world.steps();
}

void RunRenderer::progressLine(const sim::World& world, bool last) {
  if (!options_.progress) return;
  // A terminal gets one line rewritten in place; a log gets a line every 25 frames.
  static const bool tty = isatty(STDERR_FILENO);
  if (!tty && !last && frames_ % 25 != 0) return;
  std::fprintf(stderr, "%s%s: t = %.0f s, %zu frames%s", tty ? "\r" : "",
               world.scenario().name.c_str(), world.time(), frames_, (last || !tty) ? "\n" : "");
  std::fflush(stderr);
}

void RunRenderer::afterStep(const sim::World& world) {
  if (wantFrame(world)) {
    frame(world);
    progressLine(world, false);
  }
}

size_t RunRenderer::finish(const sim::World& world) {
  // The last state always gets a frame, so a video ends on the outcome.
  if ((options_.frames || video_) && lastFrameStep_ != world.steps()) frame(world);
  if (options_.figures) {
    // The figures are stills like the paper's: no HUD (frames and videos keep theirs).
    FigureOptions still = options_.figure;
    still.hud = false;
    pngs_.submit(outDir_ + "/figure.png", renderer_.render(missionScene(world, still)));
    const std::vector<Leg> legs = missionLegs(world);
    for (size_t i = 0; i < legs.size(); ++i) {
      pngs_.submit(outDir_ + "/leg-" + std::to_string(i + 1) + ".png",
                   renderer_.render(legScene(world, i, still)));
    }
  }
  const render::PngWriteStatus status = pngs_.finish();
  progressLine(world, true);
  if (!status.ok) throw io::OutputError("writing PNGs: " + status.firstError);
  if (video_) {
    const render::VideoResult v = video_->close();
    if (!v.ok) throw io::OutputError(options_.video + ": " + v.error);
  }
  return frames_;
}

}  // namespace uav::figure
