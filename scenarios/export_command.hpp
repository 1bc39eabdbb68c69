// `felis export --mjcf MODEL.yaml [--out FILE]`: the cat of a model file as MuJoCo MJCF
// (engine/body/mjcf_export.hpp), on the default world (WorldSpec: 1 ms, g = 9.81, friction 0.9,
// flat ground, no drop).
#pragma once

#include <filesystem>
#include <string>

namespace felis::scenarios {

struct ExportOptions {
  std::filesystem::path mjcf_model;  // the model file to export
  std::filesystem::path out;         // written atomically; empty = the document is returned only
};

// Returns the MJCF document, and writes it to options.out when that is set. A bad model file
// throws config::ConfigError (file:line:col) before anything is written.
std::string run_export(const ExportOptions& options);

}  // namespace felis::scenarios
