#include "python/team_views.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "python/arguments.h"
#include "python/json_convert.h"
#include "team/team_report.h"

namespace uav::python {

namespace py = pybind11;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

py::tuple point(const planner::Vec2& p) {
  return py::make_tuple(p.x(), p.y());
}

py::object finiteOrNone(double x) {
  return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
}

py::list targetIds(const team::TeamWorld& w, const std::vector<int>& targets) {
  py::list out;
  for (int t : targets) out.append(w.targetSpecs()[size_t(t)].id);
  return out;
}

py::list uavIds(const team::TeamWorld& w, const std::vector<int>& uavs) {
  py::list out;
  for (int u : uavs) out.append(w.uavs()[size_t(u)].spec.id);
  return out;
}

}  // namespace

py::list teamUavList(const team::TeamWorld& w) {
  py::list out;
  for (const team::TeamUav& u : w.uavs()) {
    py::dict d;
    d["id"] = u.spec.id;
    d["status"] = std::string(team::toString(u.status));
    d["status_reason"] = u.statusReason;
    d["position_km"] = point(u.flight.position);
    d["heading_deg"] = u.flight.heading * kRadToDeg;
    d["speed_km_s"] = u.speed;
    d["route"] = targetIds(w, u.route);
    d["distance_flown_km"] = u.distanceFlown;
    out.append(d);
  }
  return out;
}

py::list teamTargetList(const team::TeamWorld& w) {
  py::list out;
  for (size_t i = 0; i < w.targets().size(); ++i) {
    const team::TeamTarget& t = w.targets()[i];
    py::dict d;
    d["id"] = w.targetSpecs()[i].id;
    d["position_km"] = point(t.position);
    d["hit"] = t.hit;
    d["hit_time_s"] = t.hit ? py::object(py::float_(t.hitTime)) : py::object(py::none());
    d["present"] = t.present;
    d["required_uavs"] = w.targetSpecs()[i].requiredUavs;
    d["attacked_by"] = uavIds(w, t.attackedBy);
    out.append(d);
  }
  return out;
}

py::object allocationList(const team::TeamWorld& w) {
  return pythonFromJson(team::allocationsJson(w)["allocations"]);
}

py::dict separationDict(const team::TeamWorld& w) {
  const team::SeparationReport r = w.separation();
  const bool met = std::isfinite(r.minimumKm);  // two UAVs were in the air at once
  py::list conflicts;
  for (const team::SeparationConflict& c : r.conflicts) {
    py::dict d;
    d["uavs"] = py::make_tuple(w.uavs()[c.a].spec.id, w.uavs()[c.b].spec.id);
    d["from_s"] = c.fromS;
    d["to_s"] = c.toS;
    d["closest_km"] = c.closestKm;
    d["closest_at_s"] = c.closestAtS;
    conflicts.append(d);
  }
  py::dict d;
  d["min_km"] = finiteOrNone(r.minimumKm);
  d["at_s"] = met ? py::object(py::float_(r.minimumAtS)) : py::object(py::none());
  d["uavs"] = met ? py::object(py::make_tuple(w.uavs()[r.a].spec.id, w.uavs()[r.b].spec.id))
                  : py::object(py::none());
  d["wanted_km"] = w.scenario().team.minSeparationKm;
  d["conflicts"] = conflicts;
  return d;
}

size_t uavArgument(const sim::Scenario& team, py::handle uav) {
  std::vector<std::string> ids;
  for (const sim::UavSpec& u : team.uavs) ids.push_back(u.id);
  const std::string wanted =
      "uav must be the id of one of the team's UAVs (" + quotedList(ids) + ")";
  if (!py::isinstance<py::str>(uav)) throw py::type_error(wanted + ", got " + describeObject(uav));
  const std::string id = uav.cast<std::string>();
  for (size_t u = 0; u < ids.size(); ++u)
    if (ids[u] == id) return u;
  throw py::value_error(wanted + ", got " + describeObject(uav));
}

}  // namespace uav::python
