// The optimiser's input: an abstract problem over named, bounded parameters that returns one or
// more minimised objectives and, beside them, measures that are only reported (e.g. the speed of
// each gait). engine/optimize knows nothing of YAML, scenarios or the simulator; the CLI layer
// adapts a scenario set to an Objective (scenarios/episode_objective.hpp, gait_objective.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace felis::optimize {

/// One free parameter of the search space.
struct FreeParameter {
  std::string name;    ///< Name as written in the parameter file (e.g. "G_BFA_L"), default "".
  double lower = 0.0;  ///< Lower bound of the search interval (parameter's unit), default 0.
  double upper = 1.0;  ///< Upper bound of the search interval (parameter's unit), default 1.
  double value = 0.0;  ///< The start value (initial_spread, CMA-ES's mean), default 0.
};

/// What one evaluation returns: objective_names().size() objectives (all minimised), followed by
/// measure_names().size() reported measures, in that order.
using Evaluation = std::vector<double>;

class Objective {
 public:
  virtual ~Objective();
  /// Number of decision variables.
  virtual std::size_t dimension() const = 0;
  /// Names of the minimised objectives, at least one. Default {"F1", "F2"} (the paper's).
  virtual std::vector<std::string> objective_names() const;
  /// Names of the reported measures (not optimised). Default none.
  virtual std::vector<std::string> measure_names() const;
  /// Thread-safe and deterministic: the same x gives the same result on any thread, at any time.
  /// x has dimension() entries inside the bounds the optimiser was given. Returns the objectives
  /// then the measures (value_count() numbers).
  virtual Evaluation evaluate(const std::vector<double>& x) const = 0;

  std::size_t objective_count() const { return objective_names().size(); }
  std::size_t value_count() const { return objective_names().size() + measure_names().size(); }
};

}  // namespace felis::optimize
