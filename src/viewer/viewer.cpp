#include "viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/errors.h"
#include "render/png_writer.h"

namespace uav::viewer {

std::vector<Command> shortcutsFor(const render::UiInput& input) {
  std::vector<Command> out;
  if (input.ctrl || input.alt || input.super) return out;
  for (render::UiKey key : input.keysPressed) {
    if (key == render::UiKey::Space) out.push_back(Command::TogglePlay);
    if (key == render::UiKey::RightArrow) out.push_back(Command::Step);
    if (key == render::UiKey::Escape) out.push_back(Command::Quit);
  }
  for (char c : input.text) {
    switch (c) {
      case 'r':
      case 'R':
        out.push_back(Command::Restart);
        break;
      case 's':
      case 'S':
        out.push_back(Command::SavePng);
        break;
      case 'q':
      case 'Q':
        out.push_back(Command::Quit);
        break;
      case 'p':
      case 'P':
        out.push_back(Command::TogglePanel);
        break;
      default:
        break;
    }
  }
  return out;
}

Viewer::Viewer(sim::Scenario scenario, ViewerOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)), playing_(options_.playing) {
  startWorld();
  setSpeed(options_.speed);
  setFollow(options_.follow);
  setOnlyUav(options_.onlyUav);
  setFollowZoom(options_.followZoom);
}

void Viewer::startWorld() {
  if (scenario_.isTeam) {
    team_ = std::make_unique<team::TeamWorld>(scenario_);
  } else {
    world_ = std::make_unique<sim::World>(scenario_);
  }
}

void Viewer::stepWorld() {
  if (team_) {
    team_->step();
  } else {
    world_->step();
  }
}

double Viewer::time() const {
  return team_ ? team_->time() : world_->time();
}

bool Viewer::done() const {
  return team_ ? team_->done() : world_->done();
}

const sim::World& Viewer::world() const {
  if (!world_) throw std::logic_error("Viewer::world(): a team's scenario (use teamWorld())");
  return *world_;
}

const team::TeamWorld& Viewer::teamWorld() const {
  if (!team_) throw std::logic_error("Viewer::teamWorld(): a lone UAV's scenario (use world())");
  return *team_;
}

int Viewer::tick(double realSeconds) {
  if (!playing_) return 0;
  if (done()) {
    pause();
    return 0;
  }
  const double dt = scenario_.sim.dt;
  owedSeconds_ += speed_ * std::clamp(realSeconds, 0.0, kMaxTickSeconds);
  int steps = 0;
  // A tiny slack so that, e.g., 25 ticks of 0.04 s at 100 s/s are exactly 25 steps of 4 s.
  while (!done() && owedSeconds_ >= dt - 1e-9) {
    stepWorld();
    owedSeconds_ -= dt;
    ++steps;
  }
  if (done()) pause();
  return steps;
}

void Viewer::play() {
  if (done()) restart();  // like a media player at the end: play from the start
  playing_ = true;
}

void Viewer::pause() {
  playing_ = false;
  owedSeconds_ = 0.0;
}

void Viewer::togglePlay() {
  if (playing_) {
    pause();
  } else {
    play();
  }
}

void Viewer::setSpeed(double s) {
  speed_ = std::clamp(std::isfinite(s) ? s : kDefaultSpeed, kMinSpeed, kMaxSpeed);
}

void Viewer::stepOnce() {
  pause();
  stepWorld();
}

void Viewer::restart() {
  startWorld();
  owedSeconds_ = 0.0;
}

double Viewer::jumpTo(double t) {
  restart();
  while (!done() && time() < t - 1e-9) stepWorld();
  return time();
}

void Viewer::setWeight(double k) {
  if (team_ || world_->done()) return;
  world_->requestWeight(k);
}

void Viewer::setFollow(std::optional<size_t> index) {
  if (index && (!team_ || *index >= team_->uavs().size())) return;
  follow_ = index;
}

void Viewer::setFollowZoom(double zoom) {
  followZoom_ =
      std::clamp(std::isfinite(zoom) ? zoom : kDefaultFollowZoom, kMinFollowZoom, kMaxFollowZoom);
}

void Viewer::setOnlyUav(std::optional<size_t> index) {
  if (index && (!team_ || *index >= team_->uavs().size())) return;
  onlyUav_ = index;
}

figure::TeamSceneOptions Viewer::teamSceneOptions() const {
  figure::TeamSceneOptions o;
  o.onlyUav = onlyUav_;
  if (team_ && follow_) {
    // The battlefield's shape at 1 / zoom of its size, centred on the UAV: the plot area keeps
    // its place and size, and the UAV stays at its centre.
    const planner::Rect& b = team_->planner().field().battlefield;
    const planner::Vec2 c = team_->uavs()[*follow_].flight.position;
    const double hw = 0.5 * (b.max.x() - b.min.x()) / followZoom_;
    const double hh = 0.5 * (b.max.y() - b.min.y()) / followZoom_;
    o.view = render::ViewRect{c.x() - hw, c.y() - hh, c.x() + hw, c.y() + hh};
  }
  return o;
}

void Viewer::setLayerShown(figure::Layer layer, bool shown) {
  if (shown) {
    options_.figure.hidden.erase(layer);
  } else {
    options_.figure.hidden.insert(layer);
  }
}

bool Viewer::layerShown(figure::Layer layer) const {
  return options_.figure.hidden.count(layer) == 0;
}

void Viewer::setHud(bool shown) {
  options_.figure.hud = shown;
}

void Viewer::setFigureSize(int widthPx, int heightPx) {
  options_.figure.widthPx = widthPx;
  options_.figure.heightPx = heightPx;
}

render::Scene Viewer::scene() const {
  if (team_) return figure::teamScene(*team_, options_.figure, teamSceneOptions());
  return figure::missionScene(*world_, options_.figure);
}

std::string Viewer::pngName() const {
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%06.0f", time());
  std::string name = scenario_.name.empty() ? std::string("uavsim") : scenario_.name;
  // A scenario name is free text: keep it a plain file name.
  for (char& c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.';
    if (!plain) c = '_';
  }
  return name + "-t" + stamp + ".png";
}

std::optional<std::string> Viewer::savePng(render::FigureRenderer& renderer) {
  const std::string path = (std::filesystem::path(options_.saveDir) / pngName()).string();
  try {
    render::writePng(path, renderer.render(scene()));
  } catch (const io::OutputError& e) {  // said on screen; the viewer goes on
    message_ = std::string("not saved: ") + e.what();
    return std::nullopt;
  }
  message_ = "saved " + path;
  return path;
}

void Viewer::apply(Command command, render::FigureRenderer* renderer) {
  switch (command) {
    case Command::TogglePlay:
      togglePlay();
      break;
    case Command::Step:
      stepOnce();
      break;
    case Command::Restart:
      restart();
      break;
    case Command::SavePng:
      if (renderer != nullptr) savePng(*renderer);
      break;
    case Command::Quit:
      quit_ = true;
      break;
    case Command::TogglePanel:
      break;
  }
}

}  // namespace uav::viewer
