#include "python/world_binding.h"

#include <pybind11/numpy.h>

#include <cstring>
#include <numbers>
#include <string>

#include "figure/layers.h"
#include "figure/mission_scene.h"
#include "python/arguments.h"
#include "python/frame_renderer.h"
#include "python/interruptible.h"
#include "python/json_convert.h"
#include "python/world_guard.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace uav::python {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// The world with the use guard every call claims and the renderer it draws with.
class PyWorld {
 public:
  explicit PyWorld(sim::Scenario scenario) : world_(std::move(scenario)) {}

  void step() {
    const WorldCall call(use_, "step()");
    const py::gil_scoped_release release;
    world_.step();  // nothing once done
  }

  std::string run() {
    const WorldCall call(use_, "run()");
    SignalPoll poll;
    {
      const py::gil_scoped_release release;
      // Between steps, so that an interrupted run keeps every step it did and goes on later.
      world_.run([&poll] { return !poll.interrupted(); });
    }
    poll.throwIfRaised();
    return std::string(sim::toString(world_.outcome()));
  }

  void requestWeight(const py::object& k) {
    const double weight = numberIn(k, "k", 0.0, 1.0);
    const WorldCall call(use_, "request_weight()");
    world_.requestWeight(weight);
  }

  py::array_t<uint8_t> render(const py::object& width, const py::object& height,
                              const py::object& hud, const py::object& hide) {
    figure::FigureOptions o;
    o.widthPx = int(wholeNumberIn(width, "width", 16, 8192));
    o.heightPx = int(wholeNumberIn(height, "height", 16, 8192));
    o.hud = boolean(hud, "hud");
    o.hidden = hiddenLayers(hide);
    const WorldCall call(use_, "render()");
    o.title = world_.scenario().render.title;
    std::shared_ptr<const render::Scene> scene;
    {
      const py::gil_scoped_release release;
      scene = std::make_shared<const render::Scene>(figure::missionScene(world_, o));
    }
    const render::Image image = frames_.render(std::move(scene), o.widthPx, o.heightPx);
    py::array_t<uint8_t> a({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)});
    std::memcpy(a.mutable_data(), image.rgb.data(), image.rgb.size());
    return a;
  }

  py::object track() {
    const WorldCall call(use_, "track()");
    return trackArray(world_);
  }

  /// Reads the world under the guard: a read while another thread steps it is refused too.
  template <class F>
  auto read(const char* what, F&& f) {
    const WorldCall call(use_, what);
    return f(static_cast<const sim::World&>(world_));
  }

  WorldUse& use() { return use_; }
  const sim::World& world() const { return world_; }

 private:
  static std::set<figure::Layer> hiddenLayers(const py::object& hide) {
    const std::string wanted =
        "hide must be a list of layer names such as ['labels', 'axes'] (or one str of them, "
        "comma-separated)";
    std::string names;
    if (py::isinstance<py::str>(hide)) {
      names = hide.cast<std::string>();
    } else {
      if (!py::isinstance<py::iterable>(hide))
        throw py::type_error(wanted + ", got " + describeObject(hide));
      for (const py::handle h : hide) {
        if (!py::isinstance<py::str>(h))
          throw py::type_error(wanted + ", got an item that is " + describeObject(h));
        names += (names.empty() ? "" : ",") + h.cast<std::string>();
      }
    }
    try {
      return figure::parseLayers(names);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("hide: ") + e.what());
    }
  }

  static py::object trackArray(const sim::World& w) {
    const std::vector<sim::TrackSample>& track = w.recording().track;
    const std::vector<sim::TargetSpec>& targets = w.scenario().targets;
    size_t idLength = 1;
    for (const sim::TargetSpec& t : targets) idLength = std::max(idLength, t.id.size());
    const py::module_ numpy = py::module_::import("numpy");
    py::list fields;
    for (const char* f : {"time_s", "x_km", "y_km", "heading_deg"})
      fields.append(py::make_tuple(f, "<f8"));
    fields.append(py::make_tuple("target", "<U" + std::to_string(idLength)));
    fields.append(py::make_tuple("plan_id", "<i4"));
    const py::ssize_t n = py::ssize_t(track.size());
    py::object out = numpy.attr("zeros")(n, numpy.attr("dtype")(fields));
    py::array_t<double> time(n), x(n), y(n), heading(n);
    py::array_t<int32_t> planId(n);
    py::list target;
    for (py::ssize_t i = 0; i < n; ++i) {
      const sim::TrackSample& s = track[size_t(i)];
      time.mutable_at(i) = s.time;
      x.mutable_at(i) = s.position.x();
      y.mutable_at(i) = s.position.y();
      heading.mutable_at(i) = s.heading * kRadToDeg;
      planId.mutable_at(i) = s.planId;
      target.append(s.target >= 0 ? targets[size_t(s.target)].id : std::string());
    }
    out["time_s"] = time;
    out["x_km"] = x;
    out["y_km"] = y;
    out["heading_deg"] = heading;
    out["target"] = target;
    out["plan_id"] = planId;
    return out;
  }

  sim::World world_;
  WorldUse use_;
  FrameRenderer frames_;
};

py::dict uavDict(const sim::World& w) {
  py::dict d;
  d["position_km"] = py::make_tuple(w.uav().position.x(), w.uav().position.y());
  d["heading_deg"] = w.uav().heading * kRadToDeg;
  return d;
}

py::list targetList(const sim::World& w) {
  py::list out;
  for (size_t i = 0; i < w.targets().size(); ++i) {
    const sim::TargetState& t = w.targets()[i];
    py::dict d;
    d["id"] = w.scenario().targets[i].id;
    d["position_km"] = py::make_tuple(t.position.x(), t.position.y());
    d["hit"] = t.hit;
    d["hit_time_s"] = t.hit ? py::object(py::float_(t.hitTime)) : py::object(py::none());
    out.append(d);
  }
  return out;
}

std::unique_ptr<PyWorld> makeWorld(const py::object& scenario) {
  if (!py::isinstance<sim::Scenario>(scenario))
    throw py::type_error(
        "scenario must be a uavsim.Scenario (from uavsim.load_scenario or "
        "uavsim.Scenario.from_dict), got " +
        describeObject(scenario));
  sim::Scenario copy = scenario.cast<const sim::Scenario&>();
  // The roadmap is built here: seconds at 100,000 threats, so on a thread of its own (Ctrl-C).
  return runInterruptibly<std::unique_ptr<PyWorld>>(
      [copy = std::make_shared<sim::Scenario>(std::move(copy))] {
        return std::make_unique<PyWorld>(std::move(*copy));
      });
}

// Which errors each call raises, for help(); the busy error applies to every call.
constexpr const char* kBusy =
    "RuntimeError: 'World is busy in another thread' while another thread's call on this World "
    "runs (a World takes one call at a time).";

std::string doc(const std::string& text, const std::string& raises) {
  return text + "\n\nRaises:\n  " + raises + (raises.empty() ? "" : "\n  ") + kBusy;
}

}  // namespace

void bindWorld(py::module_& m) {
  py::class_<PyWorld>(
      m, "World",
      "World(scenario): the time-stepped mission of a scenario (docs/simulation.md).\n\n"
      "One call at a time: while a call runs (step, run, render, ...; they release the GIL), a "
      "call on the same World from another thread raises RuntimeError 'World is busy in another "
      "thread'. Ctrl-C stops run() between two steps and render() at once, raising "
      "KeyboardInterrupt; the steps done are kept and the World can go on.\n\n"
      "Raises:\n  TypeError: scenario is not a uavsim.Scenario.\n"
      "  KeyboardInterrupt: Ctrl-C while the roadmap is built (no World is made).")
      .def(py::init(&makeWorld), py::arg("scenario"))
      .def("step", &PyWorld::step,
           doc("step() -> None\n\nAdvances one step of the scenario's dt (nothing once done).", "")
               .c_str())
      .def("run", &PyWorld::run,
           doc("run() -> str\n\nSteps until the mission ends; returns the outcome. Ctrl-C stops "
               "it between two steps (within a step's time, milliseconds on the paper scenario): "
               "KeyboardInterrupt, with the steps done kept, so a later step() or run() goes on "
               "from there and ends as an uninterrupted run would.",
               "KeyboardInterrupt: Ctrl-C (SIGINT) during the run.")
               .c_str())
      .def("request_weight", &PyWorld::requestWeight, py::arg("k"),
           doc("request_weight(k) -> None\n\nChanges k now, as a set_k event: the UAV replans at "
               "the next step (nothing once done).",
               "TypeError: k is not a number (a bool is not).\n"
               "  ValueError: k is NaN or outside [0, 1].")
               .c_str())
      .def_property_readonly(
          "time",
          [](PyWorld& w) { return w.read("time", [](const sim::World& x) { return x.time(); }); },
          "Simulated time, s.")
      .def_property_readonly(
          "steps",
          [](PyWorld& w) { return w.read("steps", [](const sim::World& x) { return x.steps(); }); },
          "Steps done.")
      .def_property_readonly(
          "done",
          [](PyWorld& w) { return w.read("done", [](const sim::World& x) { return x.done(); }); },
          "Whether the mission has ended.")
      .def_property_readonly(
          "outcome",
          [](PyWorld& w) {
            return w.read("outcome", [](const sim::World& x) {
              return std::string(sim::toString(x.outcome()));
            });
          },
          "'running', 'all_targets_hit', 'no_safe_path', 'time_limit', 'destroyed', "
          "'interrupted' or 'unreachable_with_turn_limit' (docs/errors.md).")
      .def_property_readonly(
          "uav", [](PyWorld& w) { return w.read("uav", uavDict); },
          "{'position_km': (x, y), 'heading_deg': h} now (h is NaN before the first plan).")
      .def_property_readonly(
          "targets", [](PyWorld& w) { return w.read("targets", targetList); },
          "[{'id', 'position_km': (x, y), 'hit', 'hit_time_s'}, ...] now.")
      .def_property_readonly(
          "replans",
          [](PyWorld& w) {
            return w.read("replans", [](const sim::World& x) {
              return pythonFromJson(sim::summaryJson(x)["replans"]);
            });
          },
          "summary.json's replans, so far.")
      .def(
          "summary",
          [](PyWorld& w) {
            return w.read("summary()",
                          [](const sim::World& x) { return pythonFromJson(sim::summaryJson(x)); });
          },
          doc("summary() -> dict\n\nsummary.json of the run so far, as a dict.", "").c_str())
      .def("track", &PyWorld::track,
           doc("track() -> numpy.ndarray\n\nThe flown track, one row per step (track.csv's rows, "
               "at full precision), as a NumPy structured array with fields time_s, x_km, y_km, "
               "heading_deg (float64), target (the id attacked, '' once none is left) and plan_id "
               "(int32). pandas.DataFrame(world.track()) makes a table of it.",
               "")
               .c_str())
      .def("render", &PyWorld::render, py::arg("width") = 1024, py::arg("height") = 1024,
           py::arg("hud") = true, py::arg("hide") = py::tuple(),
           doc("render(width=1024, height=1024, hud=True, hide=[]) -> numpy.ndarray\n\n"
               "The frame `uavsim render --at <time>` draws now, as an H x W x 3 uint8 array "
               "(pixel-identical). `hide` names layers to leave out (a list, or one str "
               "comma-separated): circles, voronoi, planned, flown, moves, threats, targets, uav, "
               "labels, legend, title, axes. Ctrl-C returns at once (the frame is finished in "
               "the background and dropped).",
               "TypeError: width or height is not a whole number, hud not a bool, hide not a "
               "list of str.\n"
               "  ValueError: width or height outside 16 .. 8192, an unknown layer in hide.\n"
               "  KeyboardInterrupt: Ctrl-C (SIGINT) while drawing.")
               .c_str());
}

bool withWorld(py::handle obj, const char* call, const std::function<void(const sim::World&)>& f) {
  if (!py::isinstance<PyWorld>(obj)) return false;
  PyWorld& w = obj.cast<PyWorld&>();
  const WorldCall guard(w.use(), call);
  f(w.world());
  return true;
}

}  // namespace uav::python
