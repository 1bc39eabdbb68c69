// The `felis` Python module (docs/python.md): a thin layer over scenarios/ and engine/.
#include <pybind11/eval.h>
#include <pybind11/pybind11.h>

#include "python/bindings.hpp"
#include "scenarios/config/config_error.hpp"

namespace py = pybind11;

namespace {

// felis.ConfigError(file, line, column, message): what `felis validate` refuses, with its str()
// the CLI's `file:line:col: error: message`.
constexpr const char* kConfigError = R"(
class ConfigError(ValueError):
    """A configuration problem (syntax, type, range, unknown key, missing file) at
    file:line:column (1-based; line 0 when there is no position)."""

    def __init__(self, file, line, column, message):
        self.file = file
        self.line = line
        self.column = column
        self.message = message
        if line > 0:
            text = f"{file}:{line}:{column}: error: {message}"
        else:
            text = f"{file}: error: {message}"
        super().__init__(text)
)";

}  // namespace

PYBIND11_MODULE(felis, m) {
  m.doc() =
      "felis: a neuromechanical simulator of a walking cat. load/run/run_many/Episode/optimize "
      "over the same scenarios as the felis command (docs/python.md).";
  py::exec(kConfigError, m.attr("__dict__"));
  // A handle, not an object: the module's dict keeps the class alive, and no reference is
  // released after the interpreter has gone.
  static py::handle config_error = m.attr("ConfigError");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const felis::config::ConfigError& e) {
      py::object error =
          py::reinterpret_borrow<py::object>(config_error)(e.file, e.line, e.column, e.message);
      PyErr_SetObject(config_error.ptr(), error.ptr());
    }
  });
  felis::python::bind_run(m);
  felis::python::bind_episode(m);
  felis::python::bind_optimize(m);
}
