#include "python/py_world.h"

#include <cstring>

#include "figure/team_scene.h"
#include "python/interruptible.h"

namespace uav::python {

PyWorld::PyWorld(sim::Scenario scenario) {
  if (scenario.isTeam)
    team_ = std::make_unique<team::TeamWorld>(std::move(scenario));
  else
    lone_ = std::make_unique<sim::World>(std::move(scenario));
}

void PyWorld::step() {
  const WorldCall call(use_, "step()");
  const py::gil_scoped_release release;
  if (team_)
    team_->step();  // nothing once done, as the lone world's
  else
    lone_->step();
}

std::string PyWorld::run() {
  const WorldCall call(use_, "run()");
  SignalPoll poll;
  std::string outcome;
  {
    const py::gil_scoped_release release;
    // Between steps, so that an interrupted run keeps every step it did and goes on later.
    if (team_) {
      // TeamWorld::run has no stop between steps: its loop here, with its bound on the steps.
      // Past the bound, its own run() ends the mission as an uninterrupted run would.
      const sim::Scenario& s = team_->scenario();
      const size_t maxSteps = static_cast<size_t>(s.sim.timeLimit / s.sim.dt) + 2;
      bool interrupted = false;
      while (!team_->done() && team_->steps() <= maxSteps) {
        interrupted = poll.interrupted();
        if (interrupted) break;
        team_->step();
      }
      if (!interrupted && !team_->done()) team_->run();
      outcome = team::toString(team_->outcome());
    } else {
      lone_->run([&poll] { return !poll.interrupted(); });
      outcome = sim::toString(lone_->outcome());
    }
  }
  poll.throwIfRaised();
  return outcome;
}

void PyWorld::requestWeight(double k) {
  const WorldCall call(use_, "request_weight()");
  lone_->requestWeight(k);
}

py::array_t<uint8_t> PyWorld::render(figure::FigureOptions o) {
  const WorldCall call(use_, "render()");
  o.title = scenario().render.title;
  std::shared_ptr<const render::Scene> scene;
  {
    const py::gil_scoped_release release;
    scene = std::make_shared<const render::Scene>(team_ ? figure::teamScene(*team_, o)
                                                        : figure::missionScene(*lone_, o));
  }
  const render::Image image = frames_.render(std::move(scene), o.widthPx, o.heightPx);
  py::array_t<uint8_t> a({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)});
  std::memcpy(a.mutable_data(), image.rgb.data(), image.rgb.size());
  return a;
}

}  // namespace uav::python
