#include "python/arguments.h"

#include <cmath>

#include "io/json/json_reader.h"

namespace uav::python {
namespace {

bool isBool(py::handle obj) {
  if (PyBool_Check(obj.ptr())) return true;
  const py::object numpy = py::module_::import("numpy");
  return py::isinstance(obj, numpy.attr("bool_"));
}

bool isRealNumber(py::handle obj) {
  if (isBool(obj)) return false;
  if (PyFloat_Check(obj.ptr()) || PyLong_Check(obj.ptr())) return true;
  // numbers.Real: Fraction, and NumPy's integer and floating scalars (NumPy registers them).
  return py::isinstance(obj, py::module_::import("numbers").attr("Real"));
}

}  // namespace

std::string describeObject(py::handle obj) {
  const py::handle type = reinterpret_cast<PyObject*>(Py_TYPE(obj.ptr()));
  std::string typeName = py::str(type.attr("__qualname__"));
  const std::string module = py::str(type.attr("__module__"));
  if (module != "builtins") typeName = module + "." + typeName;
  std::string repr = "its repr() failed";
  try {
    repr = py::repr(obj);
  } catch (const py::error_already_set&) {  // the message about the argument matters more
  }
  if (repr.size() > 60) repr = repr.substr(0, 57) + "...";
  const bool vowel =
      !typeName.empty() && std::string("aeiou").find(typeName[0]) != std::string::npos;
  return std::string(vowel ? "an " : "a ") + typeName + " (" + repr + ")";
}

double numberIn(py::handle obj, const std::string& name, double lo, double hi) {
  const std::string wanted = name + " must be a number in [" + io::json::formatNumber(lo) + ", " +
                             io::json::formatNumber(hi) + "]";
  if (!isRealNumber(obj)) throw py::type_error(wanted + ", got " + describeObject(obj));
  double x = NAN;
  try {
    x = py::float_(py::reinterpret_borrow<py::object>(obj));
  } catch (const py::error_already_set&) {  // an int too large for a double
    throw py::value_error(wanted + ", got " + std::string(py::repr(obj)).substr(0, 40) + "...");
  }
  if (!std::isfinite(x) || x < lo || x > hi)
    throw py::value_error(wanted + ", got " + io::json::formatNumber(x));
  return x;
}

bool isWholeNumber(py::handle obj) {
  if (isBool(obj)) return false;
  // Not any object with __index__: a NumPy array has one (for its one-element integer case).
  return PyLong_Check(obj.ptr()) ||
         py::isinstance(obj, py::module_::import("numpy").attr("integer"));
}

long long wholeNumberIn(py::handle obj, const std::string& name, long long lo, long long hi) {
  const std::string wanted =
      name + " must be a whole number in " + std::to_string(lo) + " .. " + std::to_string(hi);
  if (!isWholeNumber(obj)) throw py::type_error(wanted + ", got " + describeObject(obj));
  const py::int_ n = py::reinterpret_steal<py::int_>(PyNumber_Index(obj.ptr()));
  if (!n) throw py::error_already_set();
  // Compared as Python ints, so that 10**30 is "out of range", not an overflow.
  if (n < py::int_(lo) || n > py::int_(hi))
    throw py::value_error(wanted + ", got " + std::string(py::str(n.ptr())));
  return n.cast<long long>();
}

bool boolean(py::handle obj, const std::string& name) {
  if (!isBool(obj))
    throw py::type_error(name + " must be True or False, got " + describeObject(obj));
  return PyObject_IsTrue(obj.ptr()) == 1;
}

std::string pathArgument(py::handle obj, const std::string& name) {
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(obj) && !py::isinstance<py::bytes>(obj) &&
      !py::isinstance(obj, os.attr("PathLike")))
    throw py::type_error(name +
                         " must be a path (a str or an os.PathLike such as pathlib.Path), got " +
                         describeObject(obj));
  const std::string path = py::str(os.attr("fsdecode")(obj));
  if (path.empty()) throw py::value_error(name + " must be a path, got an empty str");
  if (path.find('\0') != std::string::npos)
    throw py::value_error(name + " must be a path, got one with a NUL character in it");
  return path;
}

std::string quotedList(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "'" : ", '") + w + "'";
  return out;
}

std::string choiceOf(py::handle obj, const std::string& name,
                     const std::vector<std::string>& choices) {
  const std::string wanted = name + " must be one of " + quotedList(choices);
  if (!py::isinstance<py::str>(obj)) throw py::type_error(wanted + ", got " + describeObject(obj));
  const std::string value = obj.cast<std::string>();
  for (const std::string& c : choices)
    if (c == value) return value;
  throw py::value_error(wanted + ", got " + std::string(py::repr(obj)));
}

}  // namespace uav::python
