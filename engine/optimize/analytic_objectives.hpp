// Analytic test problems with known answers, for testing the machinery and for `problem: zdt1`
// runs of `felis optimize` that need no simulator: two-objective problems with known Pareto
// fronts, and single-objective ones with a known minimum (for CMA-ES).
#pragma once

#include <cstddef>
#include <string>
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
  Evaluation evaluate(const std::vector<double>& x) const override;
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
  Evaluation evaluate(const std::vector<double>& x) const override;
};

/// A single-objective problem, f(x) on the box [lower, upper]^n, named "cost".
class ScalarTestObjective : public Objective {
 public:
  ScalarTestObjective(std::size_t dimension, double lower, double upper);
  std::size_t dimension() const override { return dimension_; }
  std::vector<std::string> objective_names() const override { return {"cost"}; }
  /// The search space x1..xn on [lower, upper], each starting at `start`.
  std::vector<FreeParameter> parameters(double start) const;

 protected:
  std::size_t dimension_;
  double lower_, upper_;
};

/// The sphere f = sum x_i^2 on [-5, 5]^n: minimum 0 at x = 0.
class SphereObjective final : public ScalarTestObjective {
 public:
  explicit SphereObjective(std::size_t dimension) : ScalarTestObjective(dimension, -5.0, 5.0) {}
  Evaluation evaluate(const std::vector<double>& x) const override;
};

/// Rosenbrock's f = sum_{i<n} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2 on [-5, 5]^n: minimum 0 at
/// x = (1, ..., 1), at the end of a curved valley (it needs the covariance to be learnt).
class RosenbrockObjective final : public ScalarTestObjective {
 public:
  explicit RosenbrockObjective(std::size_t dimension) : ScalarTestObjective(dimension, -5.0, 5.0) {}
  Evaluation evaluate(const std::vector<double>& x) const override;
};

}  // namespace felis::optimize
