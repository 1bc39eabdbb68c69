// The episodes an optimisation runs for one candidate: every scenario of the optimise file under
// every start-condition variant, with the candidate's controller parameters and its values of the
// free scenario keys (`free:`). Loaded once; a scenario with free keys is loaded again for each
// candidate, with the values applied as `--set` overrides, so that they pass the loader's checks.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/config/file_snapshot.hpp"
#include "scenarios/parameter_file.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

/// One free scalar of a scenario (`free: {walk.controller.cpg.period: [0.8, 1.3]}`).
struct FreeScenarioKey {
  std::string name;          ///< As written: "<scenario name>.<dotted key>".
  std::size_t scenario = 0;  ///< Position of the scenario in the optimise file's list.
  std::string key;           ///< The dotted key inside the scenario file ("controller.cpg.period").
  double lower = 0.0, upper = 1.0;  ///< Its search range.
  double start = 0.0;  ///< The value in the scenario file (the middle of the range if it has none).
};

class ScenarioInstances {
 public:
  /// `variants`: the overrides of each start-condition variant (at least one; an empty one is the
  /// scenario as written); `loaded[s][v]`: scenario file s loaded with variant v's overrides.
  /// `files_read`: the texts of the files read while `loaded` was loaded (a recording
  /// config::FileSnapshotScope): the scenarios with free keys are reloaded from them, not from
  /// disk. Every episode lasts `duration` and stops at a fall. Throws std::invalid_argument for a
  /// scenario whose controller is not `reflex`.
  ScenarioInstances(std::vector<std::filesystem::path> files,
                    std::vector<std::vector<std::string>> variants,
                    std::vector<std::vector<ScenarioSpec>> loaded, double duration,
                    ParameterFile parameters, std::vector<FreeScenarioKey> free_keys,
                    config::FileSnapshot files_read);

  std::size_t scenario_count() const { return files_.size(); }
  std::size_t variant_count() const { return variants_.size(); }
  const std::vector<FreeScenarioKey>& free_keys() const { return free_keys_; }
  const std::string& scenario_name(std::size_t scenario) const { return names_[scenario]; }
  /// Free parameters of the parameter file, then free scenario keys.
  std::size_t dimension() const { return parameter_names_.size() + free_keys_.size(); }

  /// The scenario `scenario` under variant `variant` for the candidate x (dimension() values:
  /// the parameter file's free parameters in file order, then the free keys). Thread-safe.
  ScenarioSpec instance(std::size_t scenario, std::size_t variant,
                        const std::vector<double>& x) const;

  /// The `--set` overrides of the free keys of `scenario` for the candidate x.
  std::vector<std::string> free_key_overrides(std::size_t scenario,
                                              const std::vector<double>& x) const;

 private:
  std::vector<std::filesystem::path> files_;
  std::vector<std::vector<std::string>> variants_;
  double duration_;
  ParameterFile parameters_;
  std::vector<std::string> parameter_names_;
  std::vector<FreeScenarioKey> free_keys_;
  std::vector<std::string> names_;
  std::vector<std::vector<ScenarioSpec>> loaded_;  // [scenario][variant], without free keys
  std::vector<bool> has_free_keys_;
  // The scenario, model and parameter files as the loader read them: instance() reloads the
  // scenarios with free keys from here, not from disk.
  config::FileSnapshot snapshot_;
};

}  // namespace felis::scenarios
