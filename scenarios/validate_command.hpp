// `felis validate`: read configuration files exactly as a run would, report every problem.
#pragma once

#include <string>
#include <vector>

namespace felis::scenarios {

// Prints "<file>: ok" or the file:line:col error of each file; true when all are valid.
bool validate_files(const std::vector<std::string>& files,
                    const std::vector<std::string>& overrides);

}  // namespace felis::scenarios
