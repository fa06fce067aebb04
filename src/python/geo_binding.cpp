#include "python/geo_binding.h"

#include <cstdio>

#include "geo/export.h"
#include "geo/geo_reference.h"
#include "geo/run_record.h"
#include "geo/threat_import.h"
#include "io/atomic_file.h"
#include "io/json/json_reader.h"
#include "python/arguments.h"
#include "python/interruptible.h"
#include "python/json_convert.h"
#include "python/world_binding.h"
#include "sim/summary.h"

namespace uav::python {
namespace {

const std::vector<std::string> kFormats{"geojson", "kml", "qgc-plan"};

/// A World's run as `uavsim run` would leave it in its folder and export would read it back: the
/// track at track.csv's precision, so that export(world) writes the bytes `uavsim run --export`
/// does.
geo::RunRecord recordOf(const sim::World& w) {
  geo::RunRecord r;
  r.dir = "World of " + w.scenario().name;
  r.scenario = w.scenario();
  r.summary = sim::summaryJson(w);
  r.plans = sim::plansJson(w);
  for (const sim::TrackSample& s : w.recording().track) {
    char line[96];
    std::snprintf(line, sizeof line, "%.3f,%.6f,%.6f", s.time, s.position.x(), s.position.y());
    geo::TrackPoint p;
    double x = 0, y = 0;
    std::sscanf(line, "%lf,%lf,%lf", &p.time, &x, &y);
    p.km = {x, y};
    r.track.push_back(p);
  }
  return r;
}

std::string exportRun(const py::object& runOrWorld, const py::object& format,
                      const py::object& path, const py::object& altitudeM,
                      const py::object& toleranceM, const py::object& track) {
  const std::string what = choiceOf(format, "format", kFormats);
  const std::string out = pathArgument(path, "path");
  geo::QgcOptions qgc;
  qgc.altitudeM = numberIn(altitudeM, "altitude_m", 0.0, 100000.0);
  qgc.toleranceM = numberIn(toleranceM, "tolerance_m", 0.01, 1.0e6);
  qgc.plannedTrack = choiceOf(track, "track", {"flown", "planned"}) == "planned";

  geo::RunRecord run;
  const bool world = withWorld(runOrWorld, "export()", [&](const sim::World& w) {
    if (w.steps() == 0)
      throw py::value_error(
          "run_or_world: the World has not been stepped yet, so it has no "
          "track to export; step() or run() it first");
    const py::gil_scoped_release release;
    run = recordOf(w);
  });
  if (!world) {
    if (!py::isinstance<py::str>(runOrWorld) && !py::isinstance<py::bytes>(runOrWorld) &&
        !py::isinstance(runOrWorld, py::module_::import("os").attr("PathLike")))
      throw py::type_error(
          "run_or_world must be a uavsim.World or the folder of a `uavsim run` "
          "(a str or os.PathLike), got " +
          describeObject(runOrWorld));
    const std::string dir = pathArgument(runOrWorld, "run_or_world");
    const py::gil_scoped_release release;
    run = geo::loadRunRecord(dir);
  }
  if (!run.scenario.geo)
    throw io::InputError({(world ? run.dir : run.dir + "/scenario.json") +
                          ": geo: missing: the scenario has no geo origin, so its km have "
                          "no place on the Earth; add \"geo\": {\"origin_deg\": [LAT, LON]} "
                          "(docs/scenario-format.md)"});
  std::string text, detail;
  {
    const py::gil_scoped_release release;
    const geo::GeoReference reference(*run.scenario.geo);
    if (what == "geojson") {
      text = geo::exportGeoJson(run, reference);
    } else if (what == "kml") {
      text = geo::exportKml(run, reference);
    } else {
      size_t waypoints = 0;
      text = geo::exportQgcPlan(run, reference, qgc, waypoints);
      detail = " (" + std::to_string(waypoints) + " waypoints within " +
               io::json::formatNumber(qgc.toleranceM) + " m of the " +
               (qgc.plannedTrack ? "planned" : "flown") + " track)";
    }
    io::writeFileAtomically(out, text);
  }
  return out + ": " + what + " of " + run.scenario.name + detail;
}

sim::GeoSpec originArgument(const py::object& origin) {
  const std::string wanted =
      "origin must be (latitude, longitude) in degrees, or a Scenario with a geo origin";
  if (py::isinstance<sim::Scenario>(origin)) {
    const sim::Scenario& s = origin.cast<const sim::Scenario&>();
    if (!s.geo) throw py::value_error(wanted + ": scenario " + s.name + " has no geo origin");
    return *s.geo;
  }
  if (py::isinstance<py::str>(origin) || !py::isinstance<py::sequence>(origin) ||
      py::len(origin) != 2)
    throw py::type_error(wanted + ", got " + describeObject(origin));
  const py::sequence pair = py::reinterpret_borrow<py::sequence>(origin);
  return sim::GeoSpec{numberIn(pair[0], "origin[0] (latitude)", -90.0, 90.0),
                      numberIn(pair[1], "origin[1] (longitude)", -180.0, 180.0)};
}

py::object importThreats(const py::object& path, const py::object& origin) {
  const std::string file = pathArgument(path, "path");
  const sim::GeoSpec at = originArgument(origin);
  return pythonFromJson(runInterruptibly<nlohmann::ordered_json>(
      [file, at] { return geo::importThreats(file, at); }));
}

}  // namespace

void bindGeo(py::module_& m) {
  m.def("export", &exportRun, py::arg("run_or_world"), py::arg("format"), py::arg("path"),
        py::kw_only(), py::arg("altitude_m") = 100.0, py::arg("tolerance_m") = 50.0,
        py::arg("track") = "flown",
        "export(run_or_world, format, path, *, altitude_m=100.0, tolerance_m=50.0, "
        "track='flown') -> str\n\n"
        "Writes a run for GIS and autopilot tools (docs/export.md), as `uavsim export` does: "
        "run_or_world is a World (its run so far; a finished World gives the bytes `uavsim run "
        "--export` writes) or the --out folder of `uavsim run`; format 'geojson', 'kml' or "
        "'qgc-plan'; path the file, written whole or not at all. altitude_m (in [0, 100000]), "
        "tolerance_m (in [0.01, 1e6]) and track ('flown' or 'planned') are for qgc-plan. "
        "Returns a line saying what it wrote. The scenario needs a geo origin.\n\n"
        "Raises:\n"
        "  TypeError: run_or_world is not a World or a path; an argument of the wrong type.\n"
        "  ValueError: an unknown format or track, a number out of its range, a World not yet "
        "stepped.\n"
        "  ScenarioError: the scenario has no geo origin; a run folder's file missing or bad.\n"
        "  OSError: path cannot be written.\n"
        "  RuntimeError: 'World is busy in another thread'.");
  m.def("import_threats", &importThreats, py::arg("path"), py::arg("origin"),
        "import_threats(path, origin) -> dict\n\n"
        "A GeoJSON layer of points (docs/export.md, \"Import\") as a scenario's \"threats\": "
        "{'radars': [...], 'sams': [...]}, positions in km about origin, which is (latitude, "
        "longitude) in degrees or a Scenario with a geo origin. The dict can go into a "
        "scenario dict for Scenario.from_dict.\n\n"
        "Raises:\n"
        "  TypeError: path is not a str or os.PathLike; origin not a pair of numbers.\n"
        "  ValueError: latitude outside [-90, 90], longitude outside [-180, 180], a Scenario "
        "without geo.\n"
        "  ScenarioError: the file cannot be read, or names each bad feature "
        "('FILE: features[3].properties.kill_radius_km: ...').\n"
        "  KeyboardInterrupt: Ctrl-C while it is read.");
}

}  // namespace uav::python
