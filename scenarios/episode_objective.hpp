// The optimiser's objectives for the simulated cat. Every candidate runs every scenario of the
// optimise file under every start-condition variant (ScenarioInstances):
//  - PaperObjective (`objective: paper`): F1 and F2 of eqs 28-33, combined over the scenarios by
//    `aggregate` (sum | worst) and over the variants by `variant_aggregate` (worst | mean), with
//    each scenario's steady speed reported beside (what `compromise.min_steady_speed` reads);
//  - GaitObjective (`objective: gait`): the gait terms (engine/sim/gait_terms.hpp) over the
//    episodes' summaries, summed into one cost (CMA-ES) or grouped into objectives with the
//    constraint terms added to each (NSGA-II), with the measures the terms read reported beside.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/optimize/aggregate_objective.hpp"
#include "engine/optimize/objective.hpp"
#include "engine/sim/episode.hpp"
#include "engine/sim/gait_terms.hpp"
#include "scenarios/scenario_instances.hpp"

namespace felis::scenarios {

/// How the episodes of the variants of one scenario combine (`variant_aggregate`).
enum class VariantAggregate {
  worst,  ///< the largest cost (default): the search pays for robustness
  mean    ///< the mean cost
};

/// Runs one episode of `instances` for candidate x (stop at a fall, as in the optimiser).
sim::EpisodeResult run_candidate_episode(const ScenarioInstances& instances, std::size_t scenario,
                                         std::size_t variant, const std::vector<double>& x);

class PaperObjective final : public optimize::Objective {
 public:
  PaperObjective(std::shared_ptr<const ScenarioInstances> instances,
                 optimize::Aggregate scenario_aggregate, VariantAggregate variant_aggregate);
  std::size_t dimension() const override { return instances_->dimension(); }
  /// "<scenario>.steady_speed" for every scenario: the lowest over the variants of the episode's
  /// steady speed, 0 for an episode that fell (a cat that falls does not walk).
  std::vector<std::string> measure_names() const override { return measure_names_; }
  /// (F1, F2), then the measures. Thread-safe: every call builds its own worlds.
  optimize::Evaluation evaluate(const std::vector<double>& x) const override;

 private:
  std::shared_ptr<const ScenarioInstances> instances_;
  std::vector<std::string> measure_names_;
  optimize::Aggregate scenario_aggregate_;
  VariantAggregate variant_aggregate_;
};

class GaitObjective final : public optimize::Objective {
 public:
  /// `summed`: one objective "cost", the sum of every term (CMA-ES); otherwise one objective per
  /// non-constraint term (named by its label), each plus the sum of the constraint terms.
  GaitObjective(std::shared_ptr<const ScenarioInstances> instances,
                std::vector<sim::GaitTerm> terms, VariantAggregate variant_aggregate, bool summed);
  std::size_t dimension() const override { return instances_->dimension(); }
  std::vector<std::string> objective_names() const override;
  /// "<scenario>.<measure>" for every measure a term reads, of the first variant (the scenario
  /// as written, unless the first variant changes it).
  std::vector<std::string> measure_names() const override { return measure_names_; }
  optimize::Evaluation evaluate(const std::vector<double>& x) const override;

  /// The costs of every term for the given readings ([variant][scenario]), each combined over
  /// the variants: what evaluate() sums or groups. For tests and reports.
  std::vector<double> term_costs(const std::vector<std::vector<sim::GaitReading>>& readings) const;

 private:
  struct MeasureColumn {
    std::size_t scenario;
    sim::GaitTerm term;  // the term whose value is reported
  };
  std::shared_ptr<const ScenarioInstances> instances_;
  std::vector<sim::GaitTerm> terms_;
  VariantAggregate variant_aggregate_;
  bool summed_;
  std::vector<std::string> measure_names_;
  std::vector<MeasureColumn> measure_columns_;
};

}  // namespace felis::scenarios
