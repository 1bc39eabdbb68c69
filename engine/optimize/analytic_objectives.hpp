// Analytic two-objective test problems with known Pareto fronts, for testing the machinery and for
// `problem: zdt1` runs of `felis optimize` that need no simulator.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "engine/optimize/objective.hpp"

namespace felis::optimize {

/// ZDT1 (Zitzler, Deb, Thiele 2000) on [0,1]^n:
///   f1 = x1,  g = 1 + 9 sum_{i>=2} x_i / (n - 1),  f2 = g (1 - sqrt(f1 / g)).
/// Pareto front: x_i = 0 for i >= 2, i.e. g = 1 and f2 = 1 - sqrt(f1), f1 in [0, 1].
class Zdt1Objective : public Objective {
 public:
  /// dimension >= 2 (throws std::invalid_argument otherwise).
  explicit Zdt1Objective(std::size_t dimension);
  std::size_t dimension() const override { return dimension_; }
  std::array<double, 2> evaluate(const std::vector<double>& x) const override;
  /// The search space: n parameters x1..xn on [0, 1].
  std::vector<FreeParameter> parameters() const;

 private:
  std::size_t dimension_;
};

/// Schaffer's problem N.1 on one variable x in [lower, upper]: f1 = x^2, f2 = (x - 2)^2.
/// Pareto set: x in [0, 2]; front: f2 = (sqrt(f1) - 2)^2.
class SchafferObjective : public Objective {
 public:
  std::size_t dimension() const override { return 1; }
  std::array<double, 2> evaluate(const std::vector<double>& x) const override;
};

}  // namespace felis::optimize
