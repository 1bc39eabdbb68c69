#include "engine/optimize/objective.hpp"

namespace felis::optimize {

Objective::~Objective() = default;

std::vector<std::string> Objective::objective_names() const { return {"F1", "F2"}; }

std::vector<std::string> Objective::measure_names() const { return {}; }

}  // namespace felis::optimize
