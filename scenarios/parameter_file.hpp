// Controller parameter files (configs/params/*.yaml): every reflex/PF parameter by name with its
// value, optional search range and the paper's printed value, plus the interpretation options.
// The optimiser writes its answer (best.yaml) in the same format with format_parameter_file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/reflex/controller_params.hpp"

namespace felis::scenarios {

struct ParameterEntry {
  std::string name;
  double value = 0.0;
  bool free = false;  // has a range: the optimiser may change it
  double lower = 0.0, upper = 0.0;
  std::optional<double> paper;  // Table I's printed value, when there is one
};

struct ParameterFile {
  std::filesystem::path file;
  reflex::ControllerParams params;      // defaults overwritten by the file's entries and options
  std::vector<ParameterEntry> entries;  // in file order (only those the file lists)
  std::vector<std::pair<std::string, std::string>> options;  // as written
  std::vector<ParameterEntry> free_parameters() const;
};

// Throws config::ConfigError (file:line:col): unknown parameter or option names (with a
// suggestion), values outside their own range, lower >= upper, unknown option choices, and under
// shared_table_rows: independent a second symbol of a two-symbol Table I row without a range.
ParameterFile load_parameter_file(const std::filesystem::path& file);

// Sets each named parameter of `params` (names from reflex::controller_parameter_table).
// Throws std::invalid_argument for an unknown name.
void set_parameters(reflex::ControllerParams& params, const std::vector<std::string>& names,
                    const std::vector<double>& values);

// The same file with the free parameters set to `free_values` (in free_parameters() order), in
// the format load_parameter_file reads. `header` becomes a leading comment.
std::string format_parameter_file(const ParameterFile& base, const std::vector<double>& free_values,
                                  const std::string& header);

}  // namespace felis::scenarios
