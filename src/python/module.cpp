// The `uavsim` Python module (docs/python.md): scenarios, plans, the time-stepped world, its
// frames and its exports, for notebooks and scripts. Results come back as Python dicts shaped
// like the JSON the command line writes (summary.json, plan --json), paths and pixels as NumPy
// arrays. Every argument is checked where it enters (arguments.h); a World takes one call at a
// time (world_guard.h); long calls stop on Ctrl-C (interruptible.h).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // the problems of a ScenarioError, a list of str

#include "io/atomic_file.h"
#include "python/geo_binding.h"
#include "python/interruptible.h"
#include "python/plan_binding.h"
#include "python/scenario_binding.h"
#include "python/world_binding.h"
#include "scenario/scenario.h"
#include "uavsim_version.h"

namespace py = pybind11;

PYBIND11_MODULE(uavsim, m) {
  m.doc() =
      "uavsim: UAV path planning against radars and SAM sites (Voronoi roadmap, Dijkstra, an "
      "improved artificial potential field), a time-stepped world with moving targets, its "
      "figures and its exports to GIS tools. See docs/python.md.\n\n"
      "Errors: TypeError for an argument of the wrong type, ValueError (and its subclass "
      "ScenarioError, for scenarios) for a wrong value, each naming the argument and what it "
      "must be; RuntimeError 'World is busy in another thread' for a second call on a busy "
      "World; KeyboardInterrupt when Ctrl-C stops a long call; OSError when a file cannot be "
      "written.";
  m.attr("__version__") = UAVSIM_VERSION;
  // Each docstring starts with its own signature, in Python's terms (pybind11's would say
  // "object" for every argument checked by hand).
  py::options options;
  options.disable_function_signatures();

  static py::exception<uav::io::InputError> scenarioError(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const uav::io::InputError& e) {
      // An instance of the class (py::exception's call would only set a message), to carry
      // the list of problems as an attribute.
      const auto type = py::reinterpret_borrow<py::object>(scenarioError.ptr());
      py::object error = type(py::str(e.what()));
      error.attr("problems") = py::cast(e.problems());
      PyErr_SetObject(scenarioError.ptr(), error.ptr());
    } catch (const uav::io::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  scenarioError.doc() =
      "A scenario with problems (a ValueError): str(e) lists them, e.problems is the list, each "
      "one line 'SOURCE: JSON.PATH: what is wrong' (SOURCE the file, or <dict>).";

  uav::python::bindScenario(m);
  uav::python::bindPlan(m);
  uav::python::bindWorld(m);
  uav::python::bindGeo(m);

  // A plan or a frame left running by Ctrl-C ends before the interpreter does.
  py::module_::import("atexit").attr("register")(
      py::cpp_function(&uav::python::waitForBackgroundJobs));
}
