// Several objectives (e.g. one episode per gait pattern) combined value by value into one.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/optimize/objective.hpp"

namespace felis::optimize {

/// How per-scenario evaluations become one (config key `aggregate`), value by value.
enum class Aggregate {
  sum,   ///< F_k = sum over scenarios of F_k (default): every pattern counts, trade-offs allowed.
  worst  ///< F_k = max over scenarios of F_k, each objective separately (the weakest pattern).
};

/// Parses "sum" or "worst"; throws std::invalid_argument otherwise.
Aggregate parse_aggregate(const std::string& word);

/// Evaluates x on every part and combines the results. All parts must share one dimension and
/// the same objective and measure names (the first part's are reported).
class AggregateObjective : public Objective {
 public:
  /// Throws std::invalid_argument for an empty list or parts of different dimensions.
  AggregateObjective(std::vector<std::shared_ptr<const Objective>> parts, Aggregate mode);
  std::size_t dimension() const override;
  std::vector<std::string> objective_names() const override;
  std::vector<std::string> measure_names() const override;
  Evaluation evaluate(const std::vector<double>& x) const override;

 private:
  std::vector<std::shared_ptr<const Objective>> parts_;
  Aggregate mode_;
};

}  // namespace felis::optimize
