#include "scenarios/episode_objective.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

#include "scenarios/controller_factory.hpp"

namespace felis::scenarios {
namespace {

double combine_variants(const std::vector<double>& costs, VariantAggregate mode) {
  if (mode == VariantAggregate::worst) return *std::max_element(costs.begin(), costs.end());
  double sum = 0.0;
  for (double c : costs) sum += c;
  return sum / static_cast<double>(costs.size());
}

}  // namespace

sim::EpisodeResult run_candidate_episode(const ScenarioInstances& instances, std::size_t scenario,
                                         std::size_t variant, const std::vector<double>& x) {
  const ScenarioSpec spec = instances.instance(scenario, variant, x);
  std::unique_ptr<sim::Controller> controller = make_controller(spec);
  return sim::run_episode(spec.episode, *controller);
}

PaperObjective::PaperObjective(std::shared_ptr<const ScenarioInstances> instances,
                               optimize::Aggregate scenario_aggregate,
                               VariantAggregate variant_aggregate)
    : instances_(std::move(instances)),
      scenario_aggregate_(scenario_aggregate),
      variant_aggregate_(variant_aggregate) {
  for (std::size_t s = 0; s < instances_->scenario_count(); ++s)
    measure_names_.push_back(instances_->scenario_name(s) + ".steady_speed");
}

optimize::Evaluation PaperObjective::evaluate(const std::vector<double>& x) const {
  optimize::Evaluation combined;
  std::vector<double> speeds;
  for (std::size_t s = 0; s < instances_->scenario_count(); ++s) {
    std::vector<double> f1, f2;
    double speed = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < instances_->variant_count(); ++v) {
      const sim::Summary summary = run_candidate_episode(*instances_, s, v, x).summary;
      f1.push_back(summary.fitness.F1);
      f2.push_back(summary.fitness.F2);
      speed = std::min(speed, summary.fell ? 0.0 : summary.steady_speed);
    }
    speeds.push_back(speed);
    const double scenario_f1 = combine_variants(f1, variant_aggregate_);
    const double scenario_f2 = combine_variants(f2, variant_aggregate_);
    if (combined.empty()) {
      combined = {scenario_f1, scenario_f2};
    } else if (scenario_aggregate_ == optimize::Aggregate::sum) {
      combined[0] += scenario_f1;
      combined[1] += scenario_f2;
    } else {
      combined[0] = std::max(combined[0], scenario_f1);
      combined[1] = std::max(combined[1], scenario_f2);
    }
  }
  combined.insert(combined.end(), speeds.begin(), speeds.end());
  return combined;
}

GaitObjective::GaitObjective(std::shared_ptr<const ScenarioInstances> instances,
                             std::vector<sim::GaitTerm> terms, VariantAggregate variant_aggregate,
                             bool summed)
    : instances_(std::move(instances)),
      terms_(std::move(terms)),
      variant_aggregate_(variant_aggregate),
      summed_(summed) {
  if (terms_.empty()) throw std::invalid_argument("the gait objective needs at least one term");
  std::set<std::string> seen;
  auto add_column = [&](std::size_t scenario, const sim::GaitTerm& term) {
    const std::string name =
        term.measure == sim::GaitMeasure::speed_order
            ? term.label
            : instances_->scenario_name(scenario) + "." + sim::gait_measure_name(term.measure);
    if (!seen.insert(name).second) return;
    measure_names_.push_back(name);
    measure_columns_.push_back({scenario, term});
  };
  for (const sim::GaitTerm& term : terms_) {
    if (term.measure == sim::GaitMeasure::speed_order) {
      add_column(0, term);
    } else if (term.scenarios.empty()) {
      for (std::size_t s = 0; s < instances_->scenario_count(); ++s) add_column(s, term);
    } else {
      for (std::size_t s : term.scenarios) add_column(s, term);
    }
  }
}

std::vector<std::string> GaitObjective::objective_names() const {
  if (summed_) return {"cost"};
  std::vector<std::string> names;
  for (const sim::GaitTerm& term : terms_)
    if (!term.constraint) names.push_back(term.label);
  return names;
}

std::vector<double> GaitObjective::term_costs(
    const std::vector<std::vector<sim::GaitReading>>& readings) const {
  std::vector<double> costs;
  for (const sim::GaitTerm& term : terms_) {
    std::vector<double> per_variant;
    for (const auto& variant : readings) per_variant.push_back(sim::gait_term_cost(term, variant));
    costs.push_back(combine_variants(per_variant, variant_aggregate_));
  }
  return costs;
}

optimize::Evaluation GaitObjective::evaluate(const std::vector<double>& x) const {
  std::vector<std::vector<sim::GaitReading>> readings(instances_->variant_count());
  for (std::size_t v = 0; v < instances_->variant_count(); ++v) {
    for (std::size_t s = 0; s < instances_->scenario_count(); ++s)
      readings[v].push_back(sim::gait_reading(run_candidate_episode(*instances_, s, v, x).summary));
  }
  const std::vector<double> costs = term_costs(readings);
  optimize::Evaluation values;
  if (summed_) {
    double sum = 0.0;
    for (double c : costs) sum += c;
    values.push_back(sum);
  } else {
    double penalty = 0.0;
    for (std::size_t t = 0; t < terms_.size(); ++t)
      if (terms_[t].constraint) penalty += costs[t];
    for (std::size_t t = 0; t < terms_.size(); ++t)
      if (!terms_[t].constraint) values.push_back(costs[t] + penalty);
  }
  for (const MeasureColumn& column : measure_columns_)
    values.push_back(sim::gait_term_value(column.term, readings.front(), column.scenario));
  return values;
}

}  // namespace felis::scenarios
