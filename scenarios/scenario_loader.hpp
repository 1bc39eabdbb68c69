// YAML scenario files -> ScenarioSpec, with `--set dotted.key=value` overrides applied first.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

// Throws config::ConfigError (file:line:col) for any problem in the scenario or the files it names.
ScenarioSpec load_scenario(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});

}  // namespace felis::scenarios
