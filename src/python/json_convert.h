#pragma once
// JSON and Python values, both ways. Into JSON: a Python value shaped like a JSON document (dicts,
// lists, tuples, NumPy arrays, str, numbers, bools, None) into nlohmann JSON, each problem reported
// with the JSON path of the value it is about (`threats.radars[2].position_km[0]: must be a finite
// number, got nan`), never with an offset into a text the user never wrote.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "io/json/json_reader.h"

namespace uav::python {

namespace py = pybind11;

/// The JSON of `value`. NumPy arrays count as (nested) lists, NumPy scalars as the numbers or
/// bools they hold. Adds one problem per value that JSON cannot hold (NaN or infinity, a key
/// that is not a str, an object of another type, nesting deeper than 200 levels, a container
/// that holds itself) to `problems`, and leaves it out.
nlohmann::json jsonFromPython(py::handle value, io::json::Problems& problems);

/// JSON into Python dicts, lists, str, numbers, bools and None, through Python's json module
/// (exact for doubles: both sides write and read the shortest text that reads back the same).
py::object pythonFromJson(const nlohmann::json& value);
/// The same for a document whose objects keep their keys' order.
py::object pythonFromJson(const nlohmann::ordered_json& value);

}  // namespace uav::python
