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

namespace {

FrameSource sourceOf(const sim::World& world) {
  return {world.time(), world.steps(), world.scenario().name,
          [&world](const FigureOptions& o) { return missionScene(world, o); }};
}

}  // namespace

bool RunRenderer::wantFrame(const FrameSource& source) const {
  if (!options_.frames && !video_) return false;
  if (frames_ == 0) return true;
  if (options_.frameInterval > 0.0)
    return source.time >= lastFrameTime_ + options_.frameInterval - 1e-9;
  return source.steps >= lastFrameStep_ + static_cast<size_t>(std::max(1, options_.frameEvery));
}

void RunRenderer::frame(const FrameSource& source) {
  render::Image image = renderer_.render(source.scene(options_.figure));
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
  lastFrameTime_ = source.time;
  lastFrameStep_ = source.steps;
}

void RunRenderer::progressLine(const FrameSource& source, bool last) {
  if (!options_.progress) return;
  // A terminal gets one line rewritten in place; a log gets a line every 25 frames.
  static const bool tty = isatty(STDERR_FILENO);
  if (!tty && !last && frames_ % 25 != 0) return;
  std::fprintf(stderr, "%s%s: t = %.0f s, %zu frames%s", tty ? "\r" : "", source.name.c_str(),
               source.time, frames_, (last || !tty) ? "\n" : "");
  std::fflush(stderr);
}

void RunRenderer::afterStep(const sim::World& world) {
  afterStep(sourceOf(world));
}

void RunRenderer::afterStep(const FrameSource& source) {
  if (wantFrame(source)) {
    frame(source);
    progressLine(source, false);
  }
}

size_t RunRenderer::finish(const sim::World& world) {
  const FrameSource source = sourceOf(world);
  // The last state always gets a frame, so a video ends on the outcome.
  if ((options_.frames || video_) && lastFrameStep_ != world.steps()) frame(source);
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
  closeOutputs(source);
  return frames_;
}

size_t RunRenderer::finishFrames(const FrameSource& source) {
  if ((options_.frames || video_) && lastFrameStep_ != source.steps) frame(source);
  closeOutputs(source);
  return frames_;
}

void RunRenderer::closeOutputs(const FrameSource& source) {
  const render::PngWriteStatus status = pngs_.finish();
  progressLine(source, true);
  if (!status.ok) throw io::OutputError("writing PNGs: " + status.firstError);
  if (video_) {
    const render::VideoResult v = video_->close();
    if (!v.ok) throw io::OutputError(options_.video + ": " + v.error);
  }
}

}  // namespace uav::figure
