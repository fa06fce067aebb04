#pragma once
// Checks of the arguments Python passes in, where they enter the module: each names the
// argument and what it must be, as a TypeError (the wrong kind of object) or a ValueError (the
// right kind, out of range). NumPy scalars count as the Python numbers they stand for; a bool is
// never taken for a number.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace uav::python {

namespace py = pybind11;

/// "a float (1.5)", "a str ('fast')", "a numpy.float64 (nan)": what a message says it got.
std::string describeObject(py::handle obj);

/// A real number (int, float, Fraction, NumPy integer or floating; not a bool), finite and in
/// [lo, hi]. `name` is the argument: "k must be a number in [0, 1], got a float (1.5)".
double numberIn(py::handle obj, const std::string& name, double lo, double hi);

/// True when obj is a whole number as an index: an int or a NumPy integer, not a bool.
bool isWholeNumber(py::handle obj);

/// A whole number (int or NumPy integer; not a bool, not a float) in [lo, hi].
long long wholeNumberIn(py::handle obj, const std::string& name, long long lo, long long hi);

/// True or False (or numpy.bool_); nothing else.
bool boolean(py::handle obj, const std::string& name);

/// A str or an os.PathLike (pathlib.Path, ...), as a file system path.
std::string pathArgument(py::handle obj, const std::string& name);

/// A str that is one of `choices`: "method must be one of 'paper', 'refined', ..., got 'astar'".
std::string choiceOf(py::handle obj, const std::string& name,
                     const std::vector<std::string>& choices);

/// `'a', 'b', 'c'`
std::string quotedList(const std::vector<std::string>& words);

}  // namespace uav::python
