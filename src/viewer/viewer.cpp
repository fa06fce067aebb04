#include "viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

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
    : scenario_(std::move(scenario)),
      options_(std::move(options)),
      world_(std::make_unique<sim::World>(scenario_)),
      playing_(options_.playing) {
  setSpeed(options_.speed);
}

int Viewer::tick(double realSeconds) {
  if (!playing_) return 0;
  if (world_->done()) {
    pause();
    return 0;
  }
  const double dt = scenario_.sim.dt;
  owedSeconds_ += speed_ * std::clamp(realSeconds, 0.0, kMaxTickSeconds);
  int steps = 0;
  // A tiny slack so that, e.g., 25 ticks of 0.04 s at 100 s/s are exactly 25 steps of 4 s.
  while (!world_->done() && owedSeconds_ >= dt - 1e-9) {
    world_->step();
    owedSeconds_ -= dt;
    ++steps;
  }
  if (world_->done()) pause();
  return steps;
}

void Viewer::play() {
  if (world_->done()) restart();  // like a media player at the end: play from the start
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
  world_->step();
}

void Viewer::restart() {
  world_ = std::make_unique<sim::World>(scenario_);
  owedSeconds_ = 0.0;
}

double Viewer::jumpTo(double t) {
  restart();
  while (!world_->done() && world_->time() < t - 1e-9) world_->step();
  return world_->time();
}

void Viewer::setWeight(double k) {
  if (world_->done()) return;
  world_->requestWeight(k);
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
  return figure::missionScene(*world_, options_.figure);
}

std::string Viewer::pngName() const {
  char time[32];
  std::snprintf(time, sizeof time, "%06.0f", world_->time());
  std::string name = scenario_.name.empty() ? std::string("uavsim") : scenario_.name;
  // A scenario name is free text: keep it a plain file name.
  for (char& c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.';
    if (!plain) c = '_';
  }
  return name + "-t" + time + ".png";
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
