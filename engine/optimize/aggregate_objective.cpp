#include "engine/optimize/aggregate_objective.hpp"

#include <algorithm>
#include <stdexcept>

namespace felis::optimize {

Aggregate parse_aggregate(const std::string& word) {
  if (word == "sum") return Aggregate::sum;
  if (word == "worst") return Aggregate::worst;
  throw std::invalid_argument("aggregate must be 'sum' or 'worst', got '" + word + "'");
}

AggregateObjective::AggregateObjective(std::vector<std::shared_ptr<const Objective>> parts,
                                       Aggregate mode)
    : parts_(std::move(parts)), mode_(mode) {
  if (parts_.empty()) throw std::invalid_argument("AggregateObjective needs at least one part");
  for (const auto& part : parts_) {
    if (!part || part->dimension() != parts_.front()->dimension() ||
        part->value_count() != parts_.front()->value_count()) {
      throw std::invalid_argument(
          "AggregateObjective parts must share one dimension and one number of values");
    }
  }
}

std::size_t AggregateObjective::dimension() const { return parts_.front()->dimension(); }

std::vector<std::string> AggregateObjective::objective_names() const {
  return parts_.front()->objective_names();
}

std::vector<std::string> AggregateObjective::measure_names() const {
  return parts_.front()->measure_names();
}

Evaluation AggregateObjective::evaluate(const std::vector<double>& x) const {
  Evaluation combined = parts_.front()->evaluate(x);
  for (std::size_t i = 1; i < parts_.size(); ++i) {
    const Evaluation f = parts_[i]->evaluate(x);
    for (std::size_t k = 0; k < combined.size() && k < f.size(); ++k) {
      combined[k] = mode_ == Aggregate::sum ? combined[k] + f[k] : std::max(combined[k], f[k]);
    }
  }
  return combined;
}

}  // namespace felis::optimize
