#include "python/scenario_binding.h"

#include <cmath>
#include <numbers>

#include "io/json/json_reader.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "python/json_convert.h"

namespace uav::python {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr const char* kDictSource = "<dict>";

py::tuple point(const planner::Vec2& p) {
  return py::make_tuple(p.x(), p.y());
}

/// The radars as a scenario file spells them (gains resolved to the ones in force).
py::list radarList(const sim::Scenario& s) {
  py::list out;
  for (const planner::Radar& r : s.threats.radars) {
    py::dict d;
    d["id"] = r.id;
    d["position_km"] = point(r.position);
    d["kill_radius_km"] = r.killRadius;
    d["gain_km4"] = r.gain;
    out.append(d);
  }
  return out;
}

py::list samList(const sim::Scenario& s) {
  py::list out;
  for (const planner::SamSite& r : s.threats.sams) {
    py::dict d;
    d["id"] = r.id;
    d["position_km"] = point(r.position);
    d["relative_height_km"] = r.relativeHeight;
    d["gain"] = r.gain;
    d["range_km"] = r.range;
    out.append(d);
  }
  return out;
}

py::list targetList(const sim::Scenario& s) {
  py::list out;
  for (const sim::TargetSpec& t : s.targets) {
    py::list moves;
    for (const sim::TargetMove& m : t.moves) {
      py::dict move;
      move["at_s"] = m.atTime;
      if (m.to) {
        move["to_km"] = point(*m.to);
      } else {
        move["direction_deg"] = m.directionRad * kRadToDeg;
        move["distance_km"] = m.distance;
      }
      moves.append(move);
    }
    py::dict d;
    d["id"] = t.id;
    d["position_km"] = point(t.position);
    d["moves"] = moves;
    out.append(d);
  }
  return out;
}

/// The UAVs as a team's file spells its "uavs" (a one-UAV file's "uav" too, with the id "UAV"
/// its runs give it, and no speed range, a team's key); optional keys only where given.
py::list uavList(const sim::Scenario& s) {
  py::list out;
  for (const sim::UavSpec& u : s.uavs) {
    py::dict d;
    d["id"] = u.id;
    d["start_km"] = point(u.start);
    if (std::isfinite(u.headingRad)) d["heading_deg"] = u.headingRad * kRadToDeg;
    d["speed_km_s"] = u.speed;
    if (s.isTeam) d["speed_range_km_s"] = py::make_tuple(u.minSpeed, u.maxSpeed);
    d["max_turn_deg_per_km"] = u.maxTurnRad * kRadToDeg;
    d["hit_radius_km"] = u.hitRadius;
    if (std::isfinite(u.sensingRange)) d["sensing_range_km"] = u.sensingRange;
    out.append(d);
  }
  return out;
}

sim::Scenario parseOnItsOwnThread(std::string text) {
  // Parsing and validating 100,000 threats takes a while: on a thread of its own (Ctrl-C).
  return runInterruptibly<sim::Scenario>(
      [text = std::make_shared<const std::string>(std::move(text))] {
        return sim::parseScenario(*text, kDictSource);
      });
}

sim::Scenario fromDict(const py::object& d) {
  if (!py::isinstance(d, py::module_::import("collections.abc").attr("Mapping")))
    throw py::type_error(
        "d must be a dict shaped like a scenario file (docs/scenario-format.md), "
        "got " +
        describeObject(d));
  io::json::Problems problems(kDictSource);
  const nlohmann::json document = jsonFromPython(d, problems);
  if (!problems.empty()) throw io::InputError(problems.list());
  return parseOnItsOwnThread(document.dump());
}

sim::Scenario load(const py::object& path) {
  const std::string file = pathArgument(path, "path");
  return runInterruptibly<sim::Scenario>([file] { return sim::loadScenario(file); });
}

}  // namespace

const sim::Scenario& scenarioArgument(py::handle obj, const char* name) {
  if (!py::isinstance<sim::Scenario>(obj))
    throw py::type_error(std::string(name) +
                         " must be a uavsim.Scenario (from uavsim.load_scenario or "
                         "uavsim.Scenario.from_dict), got " +
                         describeObject(obj));
  return obj.cast<const sim::Scenario&>();
}

void bindScenario(py::module_& m) {
  py::class_<sim::Scenario>(m, "Scenario",
                            "A loaded and validated scenario (docs/scenario-format.md); read-only.")
      .def_static(
          "from_dict", &fromDict, py::arg("d"),
          "Scenario.from_dict(d) -> Scenario\n\n"
          "A scenario from a dict shaped like a scenario file. NumPy arrays count as "
          "lists, NumPy scalars as numbers.\n\n"
          "Raises:\n"
          "  TypeError: d is not a dict.\n"
          "  ScenarioError: every problem, each with its JSON path "
          "('<dict>: threats.radars[2].position_km[0]: must be a finite number, got nan').\n"
          "  KeyboardInterrupt: Ctrl-C while it is validated.")
      .def_readonly("name", &sim::Scenario::name)
      .def_readonly("description", &sim::Scenario::description)
      .def_property_readonly(
          "start_km", [](const sim::Scenario& s) { return point(s.uav.start); },
          "(x, y) of the UAV at the start, km (a team's: its first UAV's)")
      .def_readonly("is_team", &sim::Scenario::isTeam,
                    "True when a team flies it (\"uavs\", or a team's keys: docs/teams.md)")
      .def_property_readonly("uavs", &uavList,
                             "[{'id', 'start_km': (x, y), 'heading_deg' (when given), "
                             "'speed_km_s', 'speed_range_km_s' (a team's), "
                             "'max_turn_deg_per_km', 'hit_radius_km', 'sensing_range_km' (when "
                             "given)}, ...]: a team's UAVs, or the one UAV (id 'UAV'); a new list "
                             "of dicts each time")
      .def_property_readonly("k", [](const sim::Scenario& s) { return s.planner.k; })
      .def_property_readonly(
          "method",
          [](const sim::Scenario& s) { return std::string(planner::toString(s.planner.method)); })
      .def_property_readonly(
          "geo_origin_deg",
          [](const sim::Scenario& s) -> py::object {
            if (!s.geo) return py::none();
            return py::make_tuple(s.geo->latDeg, s.geo->lonDeg);
          },
          "(latitude, longitude) of the battlefield's (0, 0) km, or None (no geo)")
      .def_property_readonly("radars", &radarList,
                             "[{'id', 'position_km': (x, y), 'kill_radius_km', 'gain_km4'}, ...]: "
                             "a new list of dicts each time, keys as in a scenario file")
      .def_property_readonly("sams", &samList,
                             "[{'id', 'position_km': (x, y), 'relative_height_km', 'gain', "
                             "'range_km'}, ...]: a new list of dicts each time")
      .def_property_readonly("targets", &targetList,
                             "[{'id', 'position_km': (x, y), 'moves': [...]}, ...] at the start; "
                             "each move {'at_s', 'to_km'} or {'at_s', 'direction_deg', "
                             "'distance_km'}")
      .def("__repr__", [](const sim::Scenario& s) {
        return "<uavsim.Scenario " + s.name + ": " + std::to_string(s.threats.radars.size()) +
               " radars, " + std::to_string(s.threats.sams.size()) + " SAM sites, " +
               std::to_string(s.targets.size()) + " targets>";
      });

  m.def("load_scenario", &load, py::arg("path"),
        "load_scenario(path) -> Scenario\n\n"
        "Loads and validates a scenario file (path: a str or os.PathLike such as pathlib.Path).\n\n"
        "Raises:\n"
        "  TypeError: path is not a str or os.PathLike.\n"
        "  ScenarioError: every problem in the file (or that it cannot be read).\n"
        "  KeyboardInterrupt: Ctrl-C while it loads.");
}

}  // namespace uav::python
