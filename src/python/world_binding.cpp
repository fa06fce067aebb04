#include "python/world_binding.h"

#include <numbers>
#include <string>

#include "figure/layers.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "python/json_convert.h"
#include "python/py_world.h"
#include "python/team_views.h"
#include "python/track_array.h"
#include "sim/summary.h"
#include "team/team_report.h"

namespace uav::python {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::set<figure::Layer> hiddenLayers(const py::object& hide) {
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

// What both kinds have, each in its own shape (read with a generic lambda, PyWorld::read).
py::list targetsOf(const sim::World& w) {
  return targetList(w);
}
py::list targetsOf(const team::TeamWorld& w) {
  return teamTargetList(w);
}
nlohmann::json summaryOf(const sim::World& w) {
  return sim::summaryJson(w);
}
nlohmann::json summaryOf(const team::TeamWorld& w) {
  return team::teamSummaryJson(w);
}

std::string flownBy(const PyWorld& w) {
  const sim::Scenario& s = w.scenario();
  return w.isTeam() ? "the team of " + s.name + " (" + std::to_string(s.uavs.size()) + " UAVs)"
                    : "one UAV (" + s.name + " has \"uav\", not \"uavs\")";
}

/// A member of the other kind of World is absent from this one: AttributeError, so that
/// hasattr(world, "uavs") says False on a one-UAV World, with what to read instead.
void require(const PyWorld& w, bool team, const char* member, const char* instead) {
  if (w.isTeam() == team) return;
  throw py::attribute_error(std::string("World.") + member + " is a " +
                            (team ? "team's" : "one-UAV") + " World's; this World flies " +
                            flownBy(w) + ": " + instead);
}

/// What NotImplementedError says (pybind11 has no class of its own for it).
[[noreturn]] void notForATeam(const std::string& what) {
  PyErr_SetString(PyExc_NotImplementedError, what.c_str());
  throw py::error_already_set();
}

py::object track(PyWorld& w, const py::object& uav) {
  if (!w.isTeam()) {
    if (!uav.is_none())
      throw py::type_error("uav: this World flies " + flownBy(w) +
                           ", whose one track is track() (no uav), got " + describeObject(uav));
    return w.readLone("track()", [](const sim::World& x) {
      return trackArray(x.recording().track, x.scenario().targets);
    });
  }
  if (uav.is_none())
    throw py::type_error(
        "track() of a team's World needs uav, the id of the UAV whose track it "
        "is (world.track('" +
        w.scenario().uavs.front().id + "'), ids in world.uavs)");
  const size_t u = uavArgument(w.scenario(), uav);
  return w.readTeam("track()", [u](const team::TeamWorld& x) {
    return trackArray(x.uavs()[u].recording.track, x.targetSpecs());
  });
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
      "World(scenario): the time-stepped mission of a scenario (docs/simulation.md), flown as "
      "`uavsim run` flies it: a team's scenario (\"uavs\") by the team's world (docs/teams.md; "
      "is_team is True), any other by the lone UAV's.\n\n"
      "Both kinds: step, run, time, steps, done, outcome, targets, summary(), track(), render. "
      "One UAV: uav, replans, request_weight. A team: uavs, allocations, separation, "
      "track(uav). A member of the other kind raises AttributeError saying what to read "
      "instead.\n\n"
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
      .def(
          "request_weight",
          [](PyWorld& w, const py::object& k) {
            if (w.isTeam())
              notForATeam(
                  "request_weight() is not built for a team's World yet: a team changes "
                  "k by a set_k event of its scenario (docs/scenario-format.md)");
            w.requestWeight(numberIn(k, "k", 0.0, 1.0));
          },
          py::arg("k"),
          doc("request_weight(k) -> None\n\nChanges k now, as a set_k event: the UAV replans at "
              "the next step (nothing once done). One UAV only.",
              "TypeError: k is not a number (a bool is not).\n"
              "  ValueError: k is NaN or outside [0, 1].\n"
              "  NotImplementedError: on a team's World (a set_k event does it there).")
              .c_str())
      .def_property_readonly(
          "is_team", &PyWorld::isTeam,
          "True when a team flies it (the scenario has \"uavs\" or a team's keys).")
      .def_property_readonly(
          "time", [](PyWorld& w) { return w.read("time", [](const auto& x) { return x.time(); }); },
          "Simulated time, s.")
      .def_property_readonly(
          "steps",
          [](PyWorld& w) { return w.read("steps", [](const auto& x) { return x.steps(); }); },
          "Steps done.")
      .def_property_readonly(
          "done", [](PyWorld& w) { return w.read("done", [](const auto& x) { return x.done(); }); },
          "Whether the mission has ended.")
      .def_property_readonly(
          "outcome",
          [](PyWorld& w) {
            return w.read("outcome",
                          [](const auto& x) { return std::string(toString(x.outcome())); });
          },
          "'running', 'all_targets_hit', 'no_safe_path', 'time_limit', 'destroyed', "
          "'interrupted' or 'unreachable_with_turn_limit' (docs/errors.md); a team's: "
          "'running', 'all_targets_hit', 'targets_unreachable', 'team_lost' or 'time_limit'.")
      .def_property_readonly(
          "uav",
          [](PyWorld& w) {
            require(w, false, "uav", "read world.uavs, a dict per UAV");
            return w.readLone("uav", uavDict);
          },
          "{'position_km': (x, y), 'heading_deg': h} now (h is NaN before the first plan). One "
          "UAV only (a team's: uavs).")
      .def_property_readonly(
          "targets",
          [](PyWorld& w) { return w.read("targets", [](const auto& x) { return targetsOf(x); }); },
          "[{'id', 'position_km': (x, y), 'hit', 'hit_time_s'}, ...] now; a team's also "
          "'present' (False until its add_target event), 'required_uavs' and 'attacked_by' (UAV "
          "ids, in the order they struck).")
      .def_property_readonly(
          "replans",
          [](PyWorld& w) {
            require(w, false, "replans",
                    "a team's are per UAV, in world.summary()['uavs'][i]['replans']");
            return w.readLone("replans", [](const sim::World& x) {
              return pythonFromJson(sim::summaryJson(x)["replans"]);
            });
          },
          "summary.json's replans, so far. One UAV only.")
      .def_property_readonly(
          "uavs",
          [](PyWorld& w) {
            require(w, true, "uavs", "read world.uav");
            return w.readTeam("uavs", teamUavList);
          },
          "A team's UAVs now: [{'id', 'status' ('flying', 'done', 'lost', 'destroyed', "
          "'unreachable_with_turn_limit'), 'status_reason', 'position_km': (x, y), "
          "'heading_deg', 'speed_km_s', 'route' (target ids in attack order, the first being "
          "attacked), 'distance_flown_km'}, ...] in the scenario's order; track(id) gives one's "
          "track. A team only.")
      .def_property_readonly(
          "allocations",
          [](PyWorld& w) {
            require(w, true, "allocations", "one UAV attacks the targets in the scenario's order");
            return w.readTeam("allocations", allocationList);
          },
          "allocations.json's list so far: each re-decision {'time_s', 'cause', 'method', 'uavs', "
          "'slots', 'costs' (None where a leg cannot be flown), 'routes' ({uav id: [target id, "
          "...]}), 'unassigned', 'value', 'allocation_ms'}. A team only.")
      .def_property_readonly(
          "separation",
          [](PyWorld& w) {
            require(w, true, "separation", "one UAV has no other to keep apart from");
            return w.readTeam("separation", separationDict);
          },
          "Of the flown tracks so far, at every sub-step: {'min_km' (None while no two UAVs flew "
          "at once), 'at_s', 'uavs' (the closest pair's ids), 'wanted_km' (the scenario's "
          "min_separation_km), 'conflicts' (summary.json's separation_conflicts: each span "
          "closer than wanted, {'uavs', 'from_s', 'to_s', 'closest_km', 'closest_at_s'})}. A "
          "team only.")
      .def(
          "summary",
          [](PyWorld& w) {
            return w.read("summary()", [](const auto& x) { return pythonFromJson(summaryOf(x)); });
          },
          doc("summary() -> dict\n\nsummary.json of the run so far, as a dict (a team's: with "
              "its 'team' section and one per UAV under 'uavs').",
              "")
              .c_str())
      .def("track", &track, py::arg("uav") = py::none(),
           doc("track(uav=None) -> numpy.ndarray\n\nThe flown track, one row per step (track.csv's "
               "rows, at full precision), as a NumPy structured array with fields time_s, x_km, "
               "y_km, heading_deg (float64), target (the id attacked, '' once none is left) and "
               "plan_id (int32). pandas.DataFrame(world.track()) makes a table of it. A team's "
               "World has one per UAV: track('UAV-1') is that UAV's (its track-UAV-1.csv).",
               "TypeError: uav given on a one-UAV World, or missing or not a str on a team's.\n"
               "  ValueError: uav is no UAV's id.")
               .c_str())
      .def(
          "render",
          [](PyWorld& w, const py::object& width, const py::object& height, const py::object& hud,
             const py::object& hide) {
            figure::FigureOptions o;
            o.widthPx = int(wholeNumberIn(width, "width", 16, 8192));
            o.heightPx = int(wholeNumberIn(height, "height", 16, 8192));
            o.hud = boolean(hud, "hud");
            o.hidden = hiddenLayers(hide);
            return w.render(std::move(o));
          },
          py::arg("width") = 1024, py::arg("height") = 1024, py::arg("hud") = true,
          py::arg("hide") = py::tuple(),
          doc("render(width=1024, height=1024, hud=True, hide=[]) -> numpy.ndarray\n\n"
              "The frame `uavsim render --at <time>` draws now, as an H x W x 3 uint8 array "
              "(pixel-identical; a team's in its UAVs' colours, a HUD line per UAV). `hide` names "
              "layers to leave out (a list, or one str comma-separated): circles, voronoi, "
              "planned, flown, moves, threats, targets, uav, labels, legend, title, axes. Ctrl-C "
              "returns at once (the frame is finished in the background and dropped).",
              "TypeError: width or height is not a whole number, hud not a bool, hide not a "
              "list of str.\n"
              "  ValueError: width or height outside 16 .. 8192, an unknown layer in hide.\n"
              "  KeyboardInterrupt: Ctrl-C (SIGINT) while drawing.")
              .c_str())
      .def("__repr__", [](PyWorld& w) {
        const sim::Scenario& s = w.scenario();  // never changed by a step: no guard
        return "<uavsim.World " + s.name + ": " +
               (w.isTeam() ? "a team of " + std::to_string(s.uavs.size()) + " UAVs" : "one UAV") +
               ">";
      });
}

bool withWorld(py::handle obj, const char* call, const std::function<void(const sim::World&)>& f) {
  if (!py::isinstance<PyWorld>(obj)) return false;
  PyWorld& w = obj.cast<PyWorld&>();
  if (w.isTeam())
    notForATeam(std::string(call) +
                " of a team's World is not built yet: `uavsim run SCENARIO --out DIR --export "
                "qgc-plan=PLANS` writes a QGroundControl .plan per UAV (docs/teams.md)");
  const WorldCall guard(w.use(), call);
  f(*w.lone());
  return true;
}

}  // namespace uav::python
