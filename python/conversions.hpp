// Python <-> C++ conversions shared by the bindings (no simulation logic here).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "engine/sim/recording.hpp"

namespace felis::python {

namespace py = pybind11;

// `--set` strings from an overrides dict (or None): "key=value", str values as they are, bools
// as true/false, every other value by its repr() (a float's repr reads back as the same double).
std::vector<std::string> override_strings(const py::handle& overrides);

// YAML text (summary.yaml, best.yaml) as Python values: maps -> dict, sequences -> list, plain
// scalars -> bool, int or float when they read as one (.nan, .inf too), else str.
py::object yaml_to_python(const std::string& text);

// A recording as {column: 1-D float64 array}, in the columns' order.
py::dict recording_columns(const sim::Recording& recording);

// A copy of n doubles as a 1-D float64 array.
py::array_t<double> to_array(const double* data, std::size_t n);

// A str, bytes or os.PathLike argument as a path string.
std::string path_string(const py::handle& path);

}  // namespace felis::python
