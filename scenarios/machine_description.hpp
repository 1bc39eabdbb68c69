// One line that says what machine a run was made on (for run records: wall times mean little
// without it).
#pragma once

#include <string>

namespace felis::scenarios {

/// "<cpu model>, <n> hardware threads, <memory> GiB, host <name>" (the parts that can be read).
std::string machine_description();

}  // namespace felis::scenarios
