// felis.optimize: `felis optimize` from Python (scenarios/optimize_command.hpp underneath).
#include <pybind11/stl.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "python/bindings.hpp"
#include "python/conversions.hpp"
#include "scenarios/optimize_command.hpp"

namespace felis::python {
namespace {

py::array_t<double> matrix(const std::vector<std::vector<double>>& rows, std::size_t columns) {
  py::array_t<double> out(
      {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(columns)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < columns; ++c) view(r, c) = rows[r][c];
  return out;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void bind_optimize(py::module_& m) {
  m.def(
      "optimize",
      [](const py::object& path, unsigned threads, const py::object& overrides,
         const py::object& out, bool resume, bool progress) {
        scenarios::OptimizeCommandOptions options;
        options.file = path_string(path);
        options.threads = threads;
        options.overrides = override_strings(overrides);
        if (!out.is_none()) options.out_dir = path_string(out);
        options.resume = resume;
        options.progress = progress ? &std::cerr : nullptr;
        scenarios::OptimizeCommandResult run;
        {
          py::gil_scoped_release release;
          run = scenarios::run_optimize_command(options);
        }
        const optimize::OptimizationResult& r = run.result;
        std::vector<std::vector<double>> front_x, front_f;
        for (std::size_t i : r.pareto) {
          front_x.push_back(r.x[i]);
          front_f.push_back(
              std::vector<double>(r.values[i].begin(), r.values[i].begin() + r.objectives));
        }
        const std::size_t dimension = r.best_x.size();
        py::dict result;
        result["out_dir"] = run.out_dir.string();
        result["generations"] = r.generations_done;
        result["evaluations"] = r.evaluations;
        result["front_x"] = matrix(front_x, dimension);
        result["front_objectives"] = matrix(front_f, r.objectives);
        result["best_x"] = to_array(r.best_x.data(), r.best_x.size());
        result["best"] = yaml_to_python(read_text(run.out_dir / "best.yaml"));
        return result;
      },
      py::arg("path"), py::arg("threads") = 2, py::arg("overrides") = py::none(),
      py::arg("out") = py::none(), py::arg("resume") = false, py::arg("progress") = false,
      "Runs `felis optimize path --threads N [--set ...] [--out DIR] [--resume]`, writing the "
      "same files, and returns a dict: out_dir, generations, evaluations, front_x and "
      "front_objectives (one row per Pareto solution, in pareto.csv's order), best_x and best "
      "(best.yaml as a dict: the best parameters by name). Releases the GIL.");
}

}  // namespace felis::python
