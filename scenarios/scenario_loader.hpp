// YAML scenario files -> ScenarioSpec, with `--set dotted.key=value` overrides applied first.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/config/map_reader.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

// Throws config::ConfigError (file:line:col) for any problem in the scenario or the files it names.
ScenarioSpec load_scenario(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});

// A scenario's `name` (any kind): non-empty, no '/', since it names the output folder.
std::string read_scenario_name(config::MapReader& root);

// Where `felis run` writes a scenario's outputs: `out` when given, else results/runs/<name>/.
std::filesystem::path run_output_dir(const std::string& out, const std::string& name);

}  // namespace felis::scenarios
