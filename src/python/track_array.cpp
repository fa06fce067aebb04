#include "python/track_array.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <numbers>
#include <string>

namespace uav::python {

namespace py = pybind11;

py::object trackArray(const std::vector<sim::TrackSample>& track,
                      const std::vector<sim::TargetSpec>& targets) {
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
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

}  // namespace uav::python
