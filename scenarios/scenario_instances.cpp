#include "scenarios/scenario_instances.hpp"

#include <stdexcept>

#include "engine/optimize/output_files.hpp"
#include "scenarios/config/file_snapshot.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

ScenarioSpec prepare_for_optimisation(ScenarioSpec spec, double duration,
                                      const ParameterFile& parameters) {
  if (spec.controller.type != "reflex") {
    throw std::invalid_argument("scenario '" + spec.name +
                                "' cannot be optimised: its controller is not 'reflex'");
  }
  spec.episode.duration = duration;
  spec.episode.stop_on_fall = true;
  // One parameter set for every scenario (the paper's headline: only the CPG input differs).
  spec.controller.reflex.reflex = parameters.params;
  return spec;
}

}  // namespace

ScenarioInstances::ScenarioInstances(std::vector<std::filesystem::path> files,
                                     std::vector<std::vector<std::string>> variants,
                                     std::vector<std::vector<ScenarioSpec>> loaded, double duration,
                                     ParameterFile parameters,
                                     std::vector<FreeScenarioKey> free_keys,
                                     config::FileSnapshot files_read)
    : files_(std::move(files)),
      variants_(std::move(variants)),
      duration_(duration),
      parameters_(std::move(parameters)),
      free_keys_(std::move(free_keys)),
      snapshot_(std::move(files_read)) {
  if (loaded.size() != files_.size() || variants_.empty())
    throw std::invalid_argument("ScenarioInstances: one list of loaded variants per file");
  for (const ParameterEntry& e : parameters_.free_parameters()) parameter_names_.push_back(e.name);
  has_free_keys_.assign(files_.size(), false);
  for (const FreeScenarioKey& key : free_keys_) has_free_keys_.at(key.scenario) = true;
  for (std::vector<ScenarioSpec>& per_variant : loaded) {
    if (per_variant.size() != variants_.size())
      throw std::invalid_argument("ScenarioInstances: one loaded scenario per variant");
    for (ScenarioSpec& spec : per_variant)
      spec = prepare_for_optimisation(std::move(spec), duration_, parameters_);
    names_.push_back(per_variant.front().name);
    loaded_.push_back(std::move(per_variant));
  }
}

std::vector<std::string> ScenarioInstances::free_key_overrides(std::size_t scenario,
                                                               const std::vector<double>& x) const {
  std::vector<std::string> overrides;
  for (std::size_t k = 0; k < free_keys_.size(); ++k) {
    if (free_keys_[k].scenario != scenario) continue;
    // Shortest round-trip text: the loader reads back exactly x's value.
    overrides.push_back(free_keys_[k].key + "=" +
                        optimize::format_number(x.at(parameter_names_.size() + k)));
  }
  return overrides;
}

ScenarioSpec ScenarioInstances::instance(std::size_t scenario, std::size_t variant,
                                         const std::vector<double>& x) const {
  if (x.size() != dimension())
    throw std::invalid_argument("ScenarioInstances: candidate of the wrong dimension");
  ScenarioSpec spec;
  if (has_free_keys_[scenario]) {
    // The free keys first, then the variant: a variant's start condition wins over a free key.
    std::vector<std::string> overrides = free_key_overrides(scenario, x);
    overrides.insert(overrides.end(), variants_[variant].begin(), variants_[variant].end());
    const config::FileSnapshotScope replay(snapshot_);
    spec = prepare_for_optimisation(load_scenario(files_[scenario], overrides), duration_,
                                    parameters_);
  } else {
    spec = loaded_[scenario][variant];
  }
  const std::vector<double> parameter_values(
      x.begin(), x.begin() + static_cast<std::ptrdiff_t>(parameter_names_.size()));
  set_parameters(spec.controller.reflex.reflex, parameter_names_, parameter_values);
  return spec;
}

}  // namespace felis::scenarios
