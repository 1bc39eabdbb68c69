// configs/models/*.yaml -> body::ModelSpec (file:line:col errors through felis::config).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/body/model_spec.hpp"
#include "engine/muscle/muscle_set.hpp"
#include "scenarios/config/map_reader.hpp"

namespace felis::scenarios {

// Reads a model file. `muscles` (when present) is left for the muscle loader: pass the reader
// back through read_model_muscles (see muscle_loader.hpp).
body::ModelSpec load_model(const std::filesystem::path& file);
body::ModelSpec read_model(config::MapReader& root);

/// A whole model file: the body and (when the file has a `muscles` block) the muscles.
struct ModelFile {
  body::ModelSpec body;
  std::optional<muscle::MuscleSetSpec> muscles;
};

/// Reads a model file (with its `base:` chain) once, after applying `model_overrides`: a
/// scenario's `--set model.<path>=value` arguments (see config::split_overrides). Every key of the
/// file must be known.
ModelFile load_model_file(const std::filesystem::path& file,
                          const std::vector<std::string>& model_overrides = {});

}  // namespace felis::scenarios
