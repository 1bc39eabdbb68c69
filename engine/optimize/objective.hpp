// The optimiser's input: an abstract two-objective problem over named, bounded parameters.
// engine/optimize knows nothing of YAML, scenarios or the simulator; the CLI layer adapts a
// scenario set to an Objective (scenarios/episode_objective.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace felis::optimize {

/// One free parameter of the search space.
struct FreeParameter {
  std::string name;    ///< Name as written in the parameter file (e.g. "G_BFA_L"), default "".
  double lower = 0.0;  ///< Lower bound of the search interval (parameter's unit), default 0.
  double upper = 1.0;  ///< Upper bound of the search interval (parameter's unit), default 1.
  double value = 0.0;  ///< The file's current value (not used by the search), default 0.
};

/// Two objectives (F1, F2), both minimised.
class Objective {
 public:
  virtual ~Objective();
  /// Number of decision variables.
  virtual std::size_t dimension() const = 0;
  /// Thread-safe and deterministic: the same x gives the same result on any thread, at any time.
  /// x has dimension() entries inside the bounds the optimiser was given.
  virtual std::array<double, 2> evaluate(const std::vector<double>& x) const = 0;
};

}  // namespace felis::optimize
