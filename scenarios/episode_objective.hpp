// The optimiser's objective for the simulated cat: one scenario, one episode per evaluation.
// The controller parameters are the parameter file's, with the free ones set from x (in the
// file's order); the scenario's own `controller.params` is replaced, so every scenario of an
// optimisation shares one parameter set (the paper's headline: only the CPG input differs).
#pragma once

#include "engine/optimize/objective.hpp"
#include "scenarios/parameter_file.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

class EpisodeObjective final : public optimize::Objective {
 public:
  // `scenario` must have a reflex controller; its duration and stop_on_fall are used as given.
  EpisodeObjective(ScenarioSpec scenario, const ParameterFile& parameters);
  std::size_t dimension() const override { return names_.size(); }
  // (F1, F2) of one episode (eqs 28-29). Thread-safe: every call builds its own world.
  std::array<double, 2> evaluate(const std::vector<double>& x) const override;

 private:
  ScenarioSpec scenario_;
  std::vector<std::string> names_;
};

}  // namespace felis::scenarios
