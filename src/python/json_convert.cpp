#include "python/json_convert.h"

#include <cmath>
#include <string>
#include <unordered_set>

#include "python/arguments.h"

namespace uav::python {
namespace {

using io::json::Problems;
using nlohmann::json;

// Deeper than any scenario: a bound on the recursion, so that no value can overflow the stack.
constexpr int kMaxDepth = 200;
// Values in all: more than a scenario of sim::kMaxThreats threats holds (about 8 each). A bound
// so that lists shared many times over (a = [b, b], b = [c, c], ...) cannot take all memory.
constexpr size_t kMaxValues = 20'000'000;
// Problems listed at most; the rest are counted.
constexpr size_t kMaxProblems = 50;
// How often a long conversion lets Python run its signal handlers (Ctrl-C), in values.
constexpr size_t kSignalCheckEvery = 100'000;

class Converter {
 public:
  explicit Converter(Problems& problems)
      : problems_(problems),
        numpy_(py::module_::import("numpy")),
        mapping_(py::module_::import("collections.abc").attr("Mapping")) {}

  /// Adds "... and N more problems" when some were left out.
  void finish() {
    if (dropped_ > 0)
      problems_.addGeneral("... and " + std::to_string(dropped_) + " more problems like these");
  }

  json convert(py::handle v, const std::string& path, int depth) {
    if (++values_ % kSignalCheckEvery == 0 && PyErr_CheckSignals() != 0)
      throw py::error_already_set();
    if (values_ > kMaxValues) {
      if (values_ == kMaxValues + 1)
        problem(path, "more than " + std::to_string(kMaxValues) +
                          " values in all, more than any scenario holds");
      return nullptr;
    }
    if (depth > kMaxDepth) {
      problem(path, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
      return nullptr;
    }
    if (v.is_none()) return nullptr;
    if (PyBool_Check(v.ptr()) || py::isinstance(v, numpy_.attr("bool_")))
      return PyObject_IsTrue(v.ptr()) == 1;
    if (py::isinstance<py::str>(v)) {
      std::string text;
      if (utf8(v, text)) return text;
      problem(path, "a str that is not valid Unicode (a lone surrogate) is not JSON");
      return nullptr;
    }
    if (isWholeNumber(v)) return integer(v, path);
    if (PyFloat_Check(v.ptr()) || py::isinstance(v, numpy_.attr("floating"))) {
      const double x = py::float_(py::reinterpret_borrow<py::object>(v));
      if (!std::isfinite(x)) {
        problem(path, "must be a finite number, got " + io::json::formatNumber(x) +
                          " (JSON has no NaN or infinity)");
        return nullptr;
      }
      return x;
    }
    if (py::isinstance(v, numpy_.attr("ndarray"))) {
      const py::object dtype = v.attr("dtype");
      const std::string kind = dtype.attr("kind").cast<std::string>();
      if (!dtype.attr("fields").is_none() || kind.size() != 1 ||
          std::string("biufU").find(kind[0]) == std::string::npos) {
        problem(path, "a NumPy array of dtype " + std::string(py::str(dtype)) +
                          " is not JSON: expected an array of numbers, bools or str");
        return nullptr;
      }
      return convert(v.attr("tolist")(), path, depth);  // nested lists of Python scalars
    }
    if (py::isinstance(v, numpy_.attr("generic"))) return convert(v.attr("item")(), path, depth);
    const bool sequence = PyList_Check(v.ptr()) || PyTuple_Check(v.ptr());
    if (sequence || py::isinstance(v, mapping_)) {
      if (!open_.insert(v.ptr()).second) {
        problem(path, "holds itself (the container it is in), which JSON cannot");
        return nullptr;
      }
      json out = sequence ? array(v, path, depth) : object(v, path, depth);
      open_.erase(v.ptr());
      return out;
    }
    problem(path, describeObject(v) +
                      " is not JSON: expected a dict, list, tuple, NumPy array, str, number, bool "
                      "or None");
    return nullptr;
  }

 private:
  static bool utf8(py::handle str, std::string& out) {
    Py_ssize_t size = 0;
    const char* data = PyUnicode_AsUTF8AndSize(str.ptr(), &size);
    if (!data) {
      PyErr_Clear();
      return false;
    }
    out.assign(data, size_t(size));
    return true;
  }

  void problem(const std::string& path, const std::string& what) {
    if (problems_.size() < kMaxProblems)
      problems_.add(path, what);
    else
      ++dropped_;
  }

  json integer(py::handle v, const std::string& path) {
    const py::int_ n = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    if (!n) throw py::error_already_set();
    int overflow = 0;
    const long long s = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
    if (overflow == 0) return static_cast<int64_t>(s);
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(n.ptr());
      if (!PyErr_Occurred()) return static_cast<uint64_t>(u);
      PyErr_Clear();
    }
    problem(path, "the whole number " + std::string(py::str(n.ptr())).substr(0, 30) +
                      "... is too large for a scenario's numbers (doubles)");
    return nullptr;
  }

  json array(py::handle v, const std::string& path, int depth) {
    json out = json::array();
    const py::sequence items = py::reinterpret_borrow<py::sequence>(v);
    for (size_t i = 0; i < items.size(); ++i)
      out.push_back(convert(items[i], io::json::indexPath(path, i), depth + 1));
    return out;
  }

  json object(py::handle v, const std::string& path, int depth) {
    json out = json::object();
    const py::object mapping = py::reinterpret_borrow<py::object>(v);
    for (const py::handle key : py::iter(mapping)) {
      if (!py::isinstance<py::str>(key)) {
        problem(path, "has a key that is " + describeObject(key) + "; JSON keys are str");
        continue;
      }
      std::string name;
      if (!utf8(key, name)) {
        problem(path, "a key that is not valid Unicode (a lone surrogate) is not JSON");
        continue;
      }
      out[name] = convert(mapping[key], io::json::childPath(path, name), depth + 1);
    }
    return out;
  }

  Problems& problems_;
  py::object numpy_;
  py::object mapping_;
  std::unordered_set<PyObject*> open_;  ///< the containers being converted, outermost first
  size_t values_ = 0;
  size_t dropped_ = 0;
};

}  // namespace

nlohmann::json jsonFromPython(py::handle value, io::json::Problems& problems) {
  Converter converter(problems);
  nlohmann::json out = converter.convert(value, "", 0);
  converter.finish();
  return out;
}

py::object pythonFromJson(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(
      value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

py::object pythonFromJson(const nlohmann::ordered_json& value) {
  return py::module_::import("json").attr("loads")(
      value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace uav::python
