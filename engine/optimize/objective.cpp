#include "engine/optimize/objective.hpp"

namespace felis::optimize {

Objective::~Objective() = default;

}  // namespace felis::optimize
