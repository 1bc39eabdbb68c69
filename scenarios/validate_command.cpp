#include "scenarios/validate_command.hpp"

#include <yaml-cpp/yaml.h>

#include <iostream>

#include "scenarios/config/config_error.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/config_value.hpp"
#include "scenarios/model_loader.hpp"
#include "scenarios/muscle_bench_scenario.hpp"
#include "scenarios/optimize_loader.hpp"
#include "scenarios/parameter_file.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

// What a file is, from its top-level keys (after its base: chain): a model has `torso`; a
// parameter file has a `parameters` mapping, while an optimisation file names its parameter file
// (`parameters: FILE`) or has one of its own keys; a muscle bench says `kind: muscle`.
std::string file_kind(const std::string& file) {
  const config::Document doc = config::Document::load(file);
  const config::MapReader root = doc.root();
  if (root.has("torso")) return "model";
  if (root.has("kind") && root.node()["kind"].IsScalar() &&
      root.node()["kind"].Scalar() == "muscle")
    return "muscle bench";
  if (root.has("parameters") && root.node()["parameters"].IsMap()) return "parameters";
  for (const char* key : {"parameters", "population", "generations", "algorithm", "objective",
                          "problem", "scenarios"}) {
    if (root.has(key)) return "optimization";
  }
  return "scenario";
}

}  // namespace

bool validate_files(const std::vector<std::string>& files,
                    const std::vector<std::string>& overrides, const std::string& get_key) {
  bool all_ok = true;
  for (const std::string& file : files) {
    try {
      const std::string kind = file_kind(file);
      if (kind == "model") {
        load_model_file(file);
      } else if (kind == "optimization") {
        load_optimize_spec(file, overrides);
      } else if (kind == "parameters") {
        load_parameter_file(file);
      } else if (kind == "muscle bench") {
        load_muscle_bench(file, overrides);
      } else {
        load_scenario(file, overrides);
      }
      if (get_key.empty()) {
        std::cout << file << ": ok (" << kind << ")\n";
      } else {
        std::cout << config_value(file, overrides, get_key) << "\n";
      }
    } catch (const config::ConfigError& e) {
      std::cerr << e.what() << "\n";
      all_ok = false;
    }
  }
  return all_ok;
}

}  // namespace felis::scenarios
