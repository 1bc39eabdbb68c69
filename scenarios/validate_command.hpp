// `felis validate`: read configuration files exactly as a run would, report every problem.
#pragma once

#include <string>
#include <vector>

namespace felis::scenarios {

// Prints "<file>: ok" or the file:line:col error of each file; true when all are valid. With
// `get_key` (one file), prints that key's value (config_value.hpp) instead of "ok".
bool validate_files(const std::vector<std::string>& files,
                    const std::vector<std::string>& overrides, const std::string& get_key = "");

}  // namespace felis::scenarios
