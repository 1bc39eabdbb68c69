// The types the `felis` module's binding files share, and one bind_* function per file.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/sim/episode.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::python {

namespace py = pybind11;

// felis.Scenario: a loaded scenario, with the file and the overrides it came from (a run with
// more overrides reloads the file with both, in order).
struct Scenario {
  std::shared_ptr<const scenarios::ScenarioSpec> spec;
  std::string path;
  std::vector<std::string> overrides;
};

// What one run needs, taken from Python arguments while the GIL is held.
struct RunRequest {
  std::string path;
  std::vector<std::string> overrides;
  std::shared_ptr<const scenarios::ScenarioSpec> spec;  // set: already loaded, no new overrides
};

// scenario_or_path: a Scenario, or a str / os.PathLike naming a scenario file. Needs the GIL.
RunRequest make_request(const py::handle& scenario_or_path, const py::handle& overrides);
// Loads the request's scenario unless it is loaded already. Needs no GIL (throws ConfigError).
std::shared_ptr<const scenarios::ScenarioSpec> load_request(const RunRequest& request);

// Pictures (video.mp4, snapshots.png) rendered during a run into a temporary folder, removed
// with the last Result that holds them.
struct RenderedPictures {
  std::filesystem::path dir;
  std::vector<std::filesystem::path> files;
  ~RenderedPictures();
};

// felis.Result: one finished episode.
struct Result {
  std::shared_ptr<const scenarios::ScenarioSpec> spec;
  sim::EpisodeResult episode;
  std::shared_ptr<RenderedPictures> pictures;  // null without rendering
};

void bind_run(py::module_& m);
void bind_episode(py::module_& m);
void bind_optimize(py::module_& m);

}  // namespace felis::python
