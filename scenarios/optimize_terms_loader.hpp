// The parts of an optimise file that describe what a candidate is scored on beyond its parameter
// file: `terms` (the gait objective), `variants` (start conditions) and `free` (free scalars of
// the scenarios). Keys and defaults: docs/optimize.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/sim/gait_terms.hpp"
#include "scenarios/config/map_reader.hpp"
#include "scenarios/scenario_instances.hpp"

namespace felis::scenarios {

/// `terms:` (a list of maps). `scenario_names` are the names of the optimise file's scenarios,
/// in order. Throws config::ConfigError at the offending key.
std::vector<sim::GaitTerm> read_gait_terms(const config::MapReader& root,
                                           const std::vector<std::string>& scenario_names);

/// `variants:` as `--set` arguments, one list per variant; a single empty variant when absent.
std::vector<std::vector<std::string>> read_variants(const config::MapReader& root);

/// `free: {<scenario>.<dotted key>: [lower, upper], ...}`. Each key is tried on its scenario (at
/// both ends of its range) so that a misspelt or non-numeric key is refused here, at its line.
std::vector<FreeScenarioKey> read_free_keys(const config::MapReader& root,
                                            const std::vector<std::string>& scenario_names,
                                            const std::vector<std::filesystem::path>& files);

}  // namespace felis::scenarios
