// The `uavsim` Python module (docs/python.md): scenarios, plans, the time-stepped world and its
// frames, for notebooks and scripts. Results come back as Python dicts shaped like the JSON the
// command line writes (summary.json, plan --json), paths and pixels as NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "figure/layers.h"
#include "figure/mission_scene.h"
#include "planner/fine_cost.h"
#include "planner/method.h"
#include "planner/planner.h"
#include "render/figure_renderer.h"
#include "sim/json_report.h"
#include "sim/scenario.h"
#include "sim/summary.h"
#include "sim/world.h"

namespace py = pybind11;
using namespace uav;

namespace {

/// nlohmann JSON -> Python objects, through Python's own json module (exact for doubles: both
/// sides write and read the shortest round-trip text).
py::object toPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

sim::Scenario scenarioFromDict(const py::dict& d) {
  const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
  return sim::parseScenario(text, "<dict>");
}

const sim::TargetSpec& targetOf(const sim::Scenario& sc, const py::object& target) {
  if (py::isinstance<py::str>(target)) {
    const std::string id = target.cast<std::string>();
    for (const sim::TargetSpec& t : sc.targets)
      if (t.id == id) return t;
    throw py::value_error("target \"" + id + "\": no such target in scenario " + sc.name);
  }
  const long n = target.cast<long>();
  if (n < 1 || size_t(n) > sc.targets.size())
    throw py::value_error("target " + std::to_string(n) + ": expected 1 .. " +
                          std::to_string(sc.targets.size()) + " (1-based) or a target id");
  return sc.targets[size_t(n - 1)];
}

void applyMethod(sim::Scenario& sc, const std::optional<std::string>& method) {
  if (!method) return;
  const auto m = planner::parseMethod(*method);
  if (!m) throw py::value_error("method \"" + *method + "\": expected paper, refined, grid or rrtstar");
  sc.planner.method = *m;
}

py::array_t<double> pathArray(const std::vector<planner::Vec2>& path) {
  py::array_t<double> a({py::ssize_t(path.size()), py::ssize_t(2)});
  auto v = a.mutable_unchecked<2>();
  for (size_t i = 0; i < path.size(); ++i) {
    v(py::ssize_t(i), 0) = path[i].x();
    v(py::ssize_t(i), 1) = path[i].y();
  }
  return a;
}

py::dict plan(sim::Scenario sc, const py::object& target, const std::optional<std::string>& method,
              const std::optional<double>& k) {
  applyMethod(sc, method);
  if (k) {
    if (!(*k >= 0.0 && *k <= 1.0)) throw py::value_error("k: expected a number in [0, 1]");
    sc.planner.k = *k;
  }
  const sim::TargetSpec& goal = targetOf(sc, target);
  planner::Plan p;
  {
    py::gil_scoped_release release;  // the roadmap and the search: seconds at 100,000 threats
    const planner::Planner planner(sc.threats, sc.planner);
    p = planner.plan(sc.uav.start, goal.position, sc.uav.headingRad);
    planner::addFineCost(planner.costModel(), planner.costPieceLength(), p);
  }
  py::dict out = toPython(sim::planJson(p, false));
  out["target"] = goal.id;
  out["path"] = pathArray(p.path);
  return out;
}

/// The world with the renderer it draws with (made at the first render of a size).
class PyWorld {
 public:
  explicit PyWorld(sim::Scenario sc) : world_(std::move(sc)) {}

  void step() {
    py::gil_scoped_release release;
    if (!world_.done()) world_.step();
  }
  std::string run() {
    {
      py::gil_scoped_release release;
      world_.run();
    }
    return std::string(sim::toString(world_.outcome()));
  }
  py::dict uav() const {
    py::dict d;
    d["position_km"] = py::make_tuple(world_.uav().position.x(), world_.uav().position.y());
    d["heading_deg"] = world_.uav().heading * 180.0 / M_PI;
    return d;
  }
  py::list targets() const {
    py::list out;
    for (size_t i = 0; i < world_.targets().size(); ++i) {
      const sim::TargetState& t = world_.targets()[i];
      py::dict d;
      d["id"] = world_.scenario().targets[i].id;
      d["position_km"] = py::make_tuple(t.position.x(), t.position.y());
      d["hit"] = t.hit;
      d["hit_time_s"] = t.hit ? py::object(py::float_(t.hitTime)) : py::object(py::none());
      out.append(d);
    }
    return out;
  }
  py::object summary() const { return toPython(sim::summaryJson(world_)); }
  py::object replans() const { return summary()["replans"]; }

  py::array_t<uint8_t> render(int width, int height, bool hud, const std::vector<std::string>& hide) {
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
      throw py::value_error("width and height: expected 16 .. 8192 px each");
    figure::FigureOptions o;
    std::string layers;
    for (const std::string& h : hide) layers += (layers.empty() ? "" : ",") + h;
    try {
      o.hidden = figure::parseLayers(layers);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("hide: ") + e.what());
    }
    o.hud = hud;
    o.title = world_.scenario().render.title;
    o.widthPx = width;
    o.heightPx = height;
    render::Image image;
    {
      py::gil_scoped_release release;
      if (!renderer_ || renderer_->width() != width || renderer_->height() != height)
        renderer_ = std::make_unique<render::FigureRenderer>(width, height);
      image = renderer_->render(figure::missionScene(world_, o));
    }
    py::array_t<uint8_t> a({py::ssize_t(height), py::ssize_t(width), py::ssize_t(3)});
    std::memcpy(a.mutable_data(), image.rgb.data(), image.rgb.size());
    return a;
  }

  sim::World& world() { return world_; }
  const sim::World& world() const { return world_; }

 private:
  sim::World world_;
  std::unique_ptr<render::FigureRenderer> renderer_;
};

}  // namespace

PYBIND11_MODULE(uavsim, m) {
  m.doc() =
      "uavsim: UAV path planning against radars and SAM sites (Voronoi roadmap, Dijkstra, an "
      "improved artificial potential field), a time-stepped world with moving targets, and its "
      "figures. See docs/python.md.";

  static py::exception<sim::ScenarioError> scenarioError(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sim::ScenarioError& e) {
      // An instance of the class (py::exception's call would only set a message), to carry
      // the list of problems as an attribute.
      const auto type = py::reinterpret_borrow<py::object>(scenarioError.ptr());
      py::object error = type(py::str(e.what()));
      error.attr("problems") = py::cast(e.problems());
      PyErr_SetObject(scenarioError.ptr(), error.ptr());
    }
  });
  scenarioError.doc() =
      "A scenario with problems: str(e) lists them, e.problems is the list, each one line "
      "'FILE: JSON.PATH: what is wrong'.";

  py::class_<sim::Scenario>(m, "Scenario", "A loaded and validated scenario (docs/scenario-format.md).")
      .def_static("from_dict", &scenarioFromDict, py::arg("d"),
                  "A scenario from a dict shaped like a scenario file. Raises ScenarioError "
                  "listing every problem.")
      .def_readonly("name", &sim::Scenario::name)
      .def_readonly("description", &sim::Scenario::description)
      .def_property_readonly("start_km", [](const sim::Scenario& s) {
        return py::make_tuple(s.uav.start.x(), s.uav.start.y());
      })
      .def_property_readonly("k", [](const sim::Scenario& s) { return s.planner.k; })
      .def_property_readonly("method", [](const sim::Scenario& s) {
        return std::string(planner::toString(s.planner.method));
      })
      .def_property_readonly("radars", [](const sim::Scenario& s) { return s.threats.radars.size(); })
      .def_property_readonly("sams", [](const sim::Scenario& s) { return s.threats.sams.size(); })
      .def_property_readonly("targets", [](const sim::Scenario& s) {
        py::list out;
        for (const sim::TargetSpec& t : s.targets)
          out.append(py::make_tuple(t.id, py::make_tuple(t.position.x(), t.position.y())));
        return out;
      }, "[(id, (x_km, y_km)), ...] at the start")
      .def("__repr__", [](const sim::Scenario& s) {
        return "<uavsim.Scenario " + s.name + ": " + std::to_string(s.threats.radars.size()) +
               " radars, " + std::to_string(s.threats.sams.size()) + " SAM sites, " +
               std::to_string(s.targets.size()) + " targets>";
      });

  m.def("load_scenario", &sim::loadScenario, py::arg("path"),
        "Loads and validates a scenario file. Raises ScenarioError listing every problem.");

  m.def("plan", &plan, py::arg("scenario"), py::arg("target") = 1, py::arg("method") = py::none(),
        py::arg("k") = py::none(),
        "plan(scenario, target=1, method=None, k=None) -> dict\n\n"
        "Plans from the scenario's start to a target (1-based number or id) with a method "
        "('paper', 'refined', 'grid', 'rrtstar'; default the scenario's) at weight k in [0, 1] "
        "(default the scenario's). Returns `uavsim plan --json`'s fields: 'status', 'reason', "
        "'k', 'cost' (fuel, radar, sam, threat, total), 'cost_fine' (the comparison's "
        "yardstick), 'length_km', 'min_radar_margin_km', 'parts', and 'path', an N x 2 NumPy "
        "array of points in km. The GIL is released while planning.");

  py::class_<PyWorld>(m, "World", "The time-stepped mission of a scenario (docs/simulation.md).")
      .def(py::init<sim::Scenario>(), py::arg("scenario"))
      .def("step", &PyWorld::step, "Advances one step of the scenario's dt (nothing once done).")
      .def("run", &PyWorld::run, "Steps until the mission ends; returns the outcome.")
      .def("request_weight", [](PyWorld& w, double k) { w.world().requestWeight(k); },
           py::arg("k"), "Changes k now, as a set_k event: the UAV replans at the next step.")
      .def_property_readonly("time", [](const PyWorld& w) { return w.world().time(); }, "s")
      .def_property_readonly("steps", [](const PyWorld& w) { return w.world().steps(); })
      .def_property_readonly("done", [](const PyWorld& w) { return w.world().done(); })
      .def_property_readonly("outcome", [](const PyWorld& w) {
        return std::string(sim::toString(w.world().outcome()));
      }, "'running', 'all_targets_hit', 'no_safe_path', 'time_limit', 'destroyed'")
      .def_property_readonly("uav", &PyWorld::uav, "{'position_km': (x, y), 'heading_deg': h}")
      .def_property_readonly("targets", &PyWorld::targets)
      .def_property_readonly("replans", &PyWorld::replans, "summary.json's replans, so far")
      .def("summary", &PyWorld::summary, "summary.json of the run so far, as a dict")
      .def("render", &PyWorld::render, py::arg("width") = 1024, py::arg("height") = 1024,
           py::arg("hud") = true, py::arg("hide") = std::vector<std::string>{},
           "render(width=1024, height=1024, hud=True, hide=[]) -> numpy.ndarray\n\n"
           "The frame `uavsim render --at <time>` draws now, as an H x W x 3 uint8 array "
           "(pixel-identical). `hide` names layers to leave out: circles, voronoi, planned, "
           "flown, moves, threats, targets, uav, labels, legend, title, axes.");
}
