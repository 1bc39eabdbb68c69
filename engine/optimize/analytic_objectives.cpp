#include "engine/optimize/analytic_objectives.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace felis::optimize {

Zdt1Objective::Zdt1Objective(std::size_t dimension) : dimension_(dimension) {
  if (dimension < 2) throw std::invalid_argument("ZDT1 needs at least 2 variables");
}

Evaluation Zdt1Objective::evaluate(const std::vector<double>& x) const {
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

Evaluation SchafferObjective::evaluate(const std::vector<double>& x) const {
  return {x[0] * x[0], (x[0] - 2.0) * (x[0] - 2.0)};
}

ScalarTestObjective::ScalarTestObjective(std::size_t dimension, double lower, double upper)
    : dimension_(dimension), lower_(lower), upper_(upper) {
  if (dimension < 1) throw std::invalid_argument("a test problem needs at least 1 variable");
}

std::vector<FreeParameter> ScalarTestObjective::parameters(double start) const {
  std::vector<FreeParameter> result;
  for (std::size_t i = 0; i < dimension_; ++i)
    result.push_back({"x" + std::to_string(i + 1), lower_, upper_, start});
  return result;
}

Evaluation SphereObjective::evaluate(const std::vector<double>& x) const {
  double sum = 0.0;
  for (double value : x) sum += value * value;
  return {sum};
}

Evaluation RosenbrockObjective::evaluate(const std::vector<double>& x) const {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double valley = x[i + 1] - x[i] * x[i];
    sum += 100.0 * valley * valley + (1.0 - x[i]) * (1.0 - x[i]);
  }
  return {sum};
}

}  // namespace felis::optimize
