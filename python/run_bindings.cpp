// felis.load, felis.run, felis.run_many, felis.Scenario, felis.Result.
#include <pybind11/stl.h>

#include <atomic>
#include <exception>
#include <random>
#include <thread>

#include "python/bindings.hpp"
#include "python/conversions.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/run_outputs.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario_loader.hpp"
#include "scenarios/summary_writer.hpp"

namespace felis::python {

RenderedPictures::~RenderedPictures() {
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
}

RunRequest make_request(const py::handle& scenario_or_path, const py::handle& overrides) {
  RunRequest request;
  const std::vector<std::string> extra = override_strings(overrides);
  if (py::isinstance<Scenario>(scenario_or_path)) {
    const Scenario& scenario = py::cast<const Scenario&>(scenario_or_path);
    request.path = scenario.path;
    request.overrides = scenario.overrides;
    if (extra.empty()) request.spec = scenario.spec;
  } else {
    request.path = path_string(scenario_or_path);
  }
  request.overrides.insert(request.overrides.end(), extra.begin(), extra.end());
  return request;
}

std::shared_ptr<const scenarios::ScenarioSpec> load_request(const RunRequest& request) {
  if (request.spec) return request.spec;
  return std::make_shared<const scenarios::ScenarioSpec>(
      scenarios::load_scenario(request.path, request.overrides));
}

namespace {

std::filesystem::path fresh_temporary_folder() {
  std::random_device seed;
  const std::filesystem::path base = std::filesystem::temp_directory_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path dir = base / ("felis-py-" + std::to_string(seed()));
    if (std::filesystem::create_directory(dir)) return dir;
  }
  throw std::runtime_error("felis.run: cannot create a temporary folder in " + base.string());
}

// One episode, as `felis run` runs it (render false: as --no-render). Needs no GIL.
Result run_one(const RunRequest& request, bool render) {
  Result result;
  result.spec = load_request(request);
  const scenarios::ScenarioSpec& spec = *result.spec;
  std::unique_ptr<sim::Controller> controller = scenarios::make_controller(spec);
  if (render && (spec.output.snapshots || spec.output.video)) {
    auto pictures = std::make_shared<RenderedPictures>();
    pictures->dir = fresh_temporary_folder();
    scenarios::RunRenderer renderer(spec.output, pictures->dir, spec.episode.duration,
                                    spec.episode.world.timestep, false);
    result.episode = sim::run_episode(spec.episode, *controller, renderer.observer());
    pictures->files = renderer.finish();
    result.pictures = pictures;
  } else {
    result.episode = sim::run_episode(spec.episode, *controller);
  }
  return result;
}

void write_result(const Result& result, const std::string& dir) {
  const std::filesystem::path out = dir;
  std::filesystem::create_directories(out);
  if (result.pictures)
    for (const std::filesystem::path& file : result.pictures->files)
      std::filesystem::copy_file(file, out / file.filename(),
                                 std::filesystem::copy_options::overwrite_existing);
  scenarios::write_run_files(*result.spec, result.episode, out, false);
}

std::vector<Result> run_batch(const std::vector<RunRequest>& requests, unsigned threads) {
  std::vector<Result> results(requests.size());
  std::vector<std::exception_ptr> errors(requests.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < requests.size(); i = next++) {
      try {
        results[i] = run_one(requests[i], false);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(threads, requests.size()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& error : errors)  // the first failure in list order
    if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A loaded scenario (felis.load).")
      .def_property_readonly(
          "name", [](const Scenario& s) { return s.spec->name; },
          "The scenario's name (its default output folder results/runs/<name>/).")
      .def_property_readonly(
          "path", [](const Scenario& s) { return s.path; }, "The scenario file.")
      .def_property_readonly(
          "overrides", [](const Scenario& s) { return s.overrides; },
          "The --set strings applied, in order.")
      .def_property_readonly(
          "duration", [](const Scenario& s) { return s.spec->episode.duration; },
          "Episode length, s.")
      .def_property_readonly(
          "timestep", [](const Scenario& s) { return s.spec->episode.world.timestep; },
          "Physics step, s.")
      .def("__repr__", [](const Scenario& s) {
        return "<felis.Scenario " + s.spec->name + " from " + s.path + ">";
      });

  py::class_<Result>(m, "Result", "One finished episode (felis.run, felis.run_many).")
      .def_property_readonly(
          "summary",
          [](const Result& r) {
            return yaml_to_python(scenarios::format_summary(r.spec->name, r.episode.summary));
          },
          "The summary as a dict with the keys (and values) of summary.yaml.")
      .def_property_readonly(
          "timeseries", [](const Result& r) { return recording_columns(r.episode.recording); },
          "The recording as {column: numpy array}, columns as in timeseries.csv.")
      .def_property_readonly(
          "columns", [](const Result& r) { return r.episode.recording.columns(); },
          "The timeseries columns in order.")
      .def_property_readonly(
          "scenario", [](const Result& r) { return r.spec->name; }, "The scenario's name.")
      .def(
          "to_pandas",
          [](const Result& r) {
            return py::module_::import("pandas").attr("DataFrame")(
                recording_columns(r.episode.recording));
          },
          "The timeseries as a pandas.DataFrame (needs pandas).")
      .def(
          "write",
          [](const Result& r, const py::object& dir) {
            const std::string path = path_string(dir);
            py::gil_scoped_release release;
            write_result(r, path);
          },
          py::arg("dir"),
          "Writes the files `felis run` writes (timeseries.csv, summary.yaml, plots; video.mp4 and "
          "snapshots.png when run with render=True) into dir (created).");

  m.def(
      "load",
      [](const py::object& path, const py::object& overrides) {
        Scenario scenario;
        scenario.path = path_string(path);
        scenario.overrides = override_strings(overrides);
        py::gil_scoped_release release;
        scenario.spec = std::make_shared<const scenarios::ScenarioSpec>(
            scenarios::load_scenario(scenario.path, scenario.overrides));
        return scenario;
      },
      py::arg("path"), py::arg("overrides") = py::none(),
      "Loads a scenario file with overrides {dotted.key: value} applied as `--set key=value` "
      "(values by repr; str as is; bools true/false). Raises felis.ConfigError for bad input.");

  m.def(
      "run",
      [](const py::object& scenario, const py::object& overrides, bool render) {
        const RunRequest request = make_request(scenario, overrides);
        py::gil_scoped_release release;
        return run_one(request, render);
      },
      py::arg("scenario"), py::arg("overrides") = py::none(), py::arg("render") = false,
      "Runs one episode of a Scenario or scenario file (with more overrides) and returns its "
      "Result. render=False is `felis run --no-render`; render=True also renders the snapshots "
      "and video the scenario asks for (kept until Result.write). Releases the GIL.");

  m.def(
      "run_many",
      [](const py::iterable& items, unsigned threads) {
        std::vector<RunRequest> requests;
        for (const py::handle& item : items) {
          if (py::isinstance<py::tuple>(item) || py::isinstance<py::list>(item)) {
            const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
            if (pair.size() != 2)
              throw py::value_error("felis.run_many: each item is (scenario, overrides)");
            requests.push_back(make_request(pair[0], pair[1]));
          } else {
            requests.push_back(make_request(item, py::none()));
          }
        }
        py::gil_scoped_release release;
        return run_batch(requests, threads);
      },
      py::arg("items"), py::arg("threads") = 1,
      "Runs a batch of (scenario_or_path, overrides) items (or bare scenarios) on `threads` "
      "threads without rendering; returns the Results in the items' order. Every episode is "
      "independent, so the results are the same at any thread count. Releases the GIL.");
}

}  // namespace felis::python
