#include "engine/optimize/analytic_objectives.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace felis::optimize {

Zdt1Objective::Zdt1Objective(std::size_t dimension) : dimension_(dimension) {
  if (dimension < 2) throw std::invalid_argument("ZDT1 needs at least 2 variables");
}

std::array<double, 2> Zdt1Objective::evaluate(const std::vector<double>& x) const {
  double tail_sum = 0.0;
  for (std::size_t i = 1; i < dimension_; ++i) tail_sum += x[i];
  const double f1 = x[0];
  const double g = 1.0 + 9.0 * tail_sum / static_cast<double>(dimension_ - 1);
  const double f2 = g * (1.0 - std::sqrt(f1 / g));
  return {f1, f2};
}

std::vector<FreeParameter> Zdt1Objective::parameters() const {
  std::vector<FreeParameter> result;
  for (std::size_t i = 0; i < dimension_; ++i) {
    result.push_back({"x" + std::to_string(i + 1), 0.0, 1.0, 0.5});
  }
  return result;
}

std::array<double, 2> SchafferObjective::evaluate(const std::vector<double>& x) const {
  return {x[0] * x[0], (x[0] - 2.0) * (x[0] - 2.0)};
}

}  // namespace felis::optimize
