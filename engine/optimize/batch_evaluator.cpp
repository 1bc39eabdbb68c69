#include "engine/optimize/batch_evaluator.hpp"

namespace felis::optimize {

BatchEvaluator::~BatchEvaluator() = default;

void ThreadBatchEvaluator::evaluate(const Objective& objective,
                                    const std::vector<std::vector<double>>& xs,
                                    const ResultSink& done) {
  evaluator_.run(xs.size(), [&](std::size_t i) { done(i, objective.evaluate(xs[i])); });
}

std::string ThreadBatchEvaluator::description() const {
  return "threads " + std::to_string(evaluator_.threads());
}

}  // namespace felis::optimize
