#include "python/plan_binding.h"

#include <pybind11/numpy.h>

#include "planner/method_registry.h"
#include "planner/planner.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "python/json_convert.h"
#include "python/scenario_binding.h"
#include "sim/json_report.h"

namespace uav::python {
namespace {

std::string targetIds(const sim::Scenario& sc) {
  std::vector<std::string> ids;
  for (const sim::TargetSpec& t : sc.targets) ids.push_back(t.id);
  return quotedList(ids);
}

/// target: a 1-based number (an int or a NumPy integer, never a bool or a float) or an id.
size_t targetIndex(const sim::Scenario& sc, const py::object& target) {
  const std::string n = std::to_string(sc.targets.size());
  const std::string wanted = "target must be a target number in 1 .. " + n +
                             " (an int, 1-based) or a target id (" + targetIds(sc) + ")";
  if (py::isinstance<py::str>(target)) {
    const std::string id = target.cast<std::string>();
    for (size_t i = 0; i < sc.targets.size(); ++i)
      if (sc.targets[i].id == id) return i;
    throw py::value_error(wanted + ", got " + std::string(py::repr(target)) +
                          ", which no target of scenario " + sc.name + " has");
  }
  if (!isWholeNumber(target)) throw py::type_error(wanted + ", got " + describeObject(target));
  const py::int_ number = py::reinterpret_steal<py::int_>(PyNumber_Index(target.ptr()));
  if (!number) throw py::error_already_set();
  if (number < py::int_(1) || number > py::int_(sc.targets.size()))
    throw py::value_error(wanted + ", got " + std::string(py::str(number.ptr())));
  return number.cast<size_t>() - 1;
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

py::dict plan(const py::object& scenario, const py::object& target, const py::object& method,
              const py::object& k) {
  auto sc = std::make_shared<sim::Scenario>(scenarioArgument(scenario, "scenario"));
  if (!method.is_none())
    sc->planner.method = *planner::parseMethod(choiceOf(method, "method", planner::methodNames()));
  sim::checkMethodSettings(sc->planner.method, *sc, "method=");
  if (!k.is_none()) sc->planner.k = numberIn(k, "k", 0.0, 1.0);
  const size_t goal = targetIndex(*sc, target);
  // The roadmap and the search (seconds at 100,000 threats) on a thread of their own, so that
  // Ctrl-C returns at once; the planner has no points to stop at inside.
  const planner::Plan p = runInterruptibly<planner::Plan>([sc, goal] {
    const planner::Planner planner(sc->threats, sc->planner);
    return planner.plan(
        {sc->uav.start, sc->targets[goal].position, sc->uav.headingRad, /*yardstick=*/true});
  });
  py::dict out = pythonFromJson(sim::planJson(p, false));
  out["target"] = sc->targets[goal].id;
  out["path"] = pathArray(p.path);
  return out;
}

}  // namespace

void bindPlan(py::module_& m) {
  // The method names from the registry (pybind11 copies the text).
  const std::string doc =
      "plan(scenario, target=1, method=None, k=None) -> dict\n\n"
      "Plans from the scenario's start to a target (a 1-based number, an int or NumPy "
      "integer, or an id) with a method (" +
      planner::methodNameList(", ") +
      "; uavsim.methods() describes them; default the "
      "scenario's) at weight k in [0, 1] (default the scenario's). Returns `uavsim plan "
      "--json`'s fields: 'status', 'reason', 'k', 'cost' (fuel, radar, sam, threat, total), "
      "'cost_fine' (the comparison's yardstick), 'length_km', 'min_radar_margin_km', 'parts', "
      "'target' (its id), and 'path', an N x 2 NumPy array of points in km. The GIL is "
      "released while planning, and Ctrl-C returns at once (the plan is finished in the "
      "background and dropped).\n\n"
      "Raises:\n"
      "  TypeError: scenario is not a Scenario; target is not an int or str (a bool or a "
      "float is not a target number); method is not a str; k is not a number.\n"
      "  ValueError: target out of 1 .. number of targets, or no target has that id; an "
      "unknown method (the message lists the known ones); k NaN or outside [0, 1].\n"
      "  KeyboardInterrupt: Ctrl-C (SIGINT) while planning.";
  m.def("plan", &plan, py::arg("scenario"), py::arg("target") = 1, py::arg("method") = py::none(),
        py::arg("k") = py::none(), doc.c_str());
  m.def(
      "methods",
      [] {
        py::list out;
        for (const planner::MethodEntry& row : planner::methodRegistry()) {
          py::dict d;
          d["name"] = std::string(row.name);
          d["description"] = std::string(row.description);
          d["settings_key"] = std::string(row.settingsKey);
          out.append(d);
        }
        return out;
      },
      "methods() -> list[dict]\n\n"
      "The planning methods, in registry order: each a dict of 'name' (what plan()'s method= "
      "and a scenario's planner.method take), 'description' and 'settings_key' (the scenario "
      "object of its settings, or '').");
}

}  // namespace uav::python
