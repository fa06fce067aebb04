#pragma once
// What a uavsim.World holds: the world that flies its scenario, as `uavsim run` chooses it (a
// team's scenario by team::TeamWorld, any other by sim::World), with the use guard every call
// claims (world_guard.h) and the renderer its frames are drawn with.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "figure/mission_scene.h"
#include "python/frame_renderer.h"
#include "python/world_guard.h"
#include "sim/world.h"
#include "team/team_world.h"

namespace uav::python {

namespace py = pybind11;

class PyWorld {
 public:
  /// Builds the roadmap: call it off the GIL (seconds at 100,000 threats).
  explicit PyWorld(sim::Scenario scenario);

  /// A team's world (scenario.isTeam). Fixed at construction, so asked without the guard.
  bool isTeam() const { return team_ != nullptr; }
  /// Never changed by a step after construction, so read without the guard.
  const sim::Scenario& scenario() const { return isTeam() ? team_->scenario() : lone_->scenario(); }

  void step();
  /// Steps to the mission's end, stopping between two steps on Ctrl-C (the steps done kept);
  /// returns the outcome.
  std::string run();
  /// The lone UAV's world only (the caller checks isTeam()).
  void requestWeight(double k);
  /// The frame of the world now, as `uavsim render --at` draws it; `o.title` is the scenario's.
  py::array_t<uint8_t> render(figure::FigureOptions o);

  /// f(world) under the guard, with world the `const sim::World&` or the
  /// `const team::TeamWorld&`: a generic f reads what both kinds have alike.
  template <class F>
  auto read(const char* what, F&& f) {
    const WorldCall call(use_, what);
    if (team_) return f(static_cast<const team::TeamWorld&>(*team_));
    return f(static_cast<const sim::World&>(*lone_));
  }
  /// f(world) under the guard, for the kind the caller checked it is.
  template <class F>
  auto readLone(const char* what, F&& f) {
    const WorldCall call(use_, what);
    return f(static_cast<const sim::World&>(*lone_));
  }
  template <class F>
  auto readTeam(const char* what, F&& f) {
    const WorldCall call(use_, what);
    return f(static_cast<const team::TeamWorld&>(*team_));
  }

  WorldUse& use() { return use_; }
  /// The lone UAV's world, nullptr for a team's.
  const sim::World* lone() const { return lone_.get(); }

 private:
  std::unique_ptr<sim::World> lone_;
  std::unique_ptr<team::TeamWorld> team_;
  WorldUse use_;
  FrameRenderer frames_;
};

}  // namespace uav::python
