// configs/params/paper.yaml, generated: the parameter list (engine/reflex/*.def) written as a
// parameter file, every parameter with its default and, for the paper's 32, its Table I range
// and printed value, every option with its default choice. `felis params --write-defaults`.
#pragma once

#include <string>

namespace felis::scenarios {

// The text of configs/params/paper.yaml, in the format load_parameter_file reads.
std::string default_parameter_file();

}  // namespace felis::scenarios
