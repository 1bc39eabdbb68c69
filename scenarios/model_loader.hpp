// configs/models/*.yaml -> body::ModelSpec (file:line:col errors through felis::config).
#pragma once

#include <filesystem>

#include "engine/body/model_spec.hpp"
#include "scenarios/config/map_reader.hpp"

namespace felis::scenarios {

// Reads a model file. `muscles` (when present) is left for the muscle loader: pass the reader
// back through read_model_muscles (see muscle_loader.hpp).
body::ModelSpec load_model(const std::filesystem::path& file);
body::ModelSpec read_model(config::MapReader& root);

}  // namespace felis::scenarios
