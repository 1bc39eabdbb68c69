#include "scenarios/episode_objective.hpp"

#include <stdexcept>

#include "scenarios/controller_factory.hpp"

namespace felis::scenarios {

EpisodeObjective::EpisodeObjective(ScenarioSpec scenario, const ParameterFile& parameters)
    : scenario_(std::move(scenario)) {
  if (scenario_.controller.type != "reflex")
    throw std::invalid_argument("scenario '" + scenario_.name +
                                "' cannot be optimised: its controller is not 'reflex'");
  scenario_.controller.reflex.reflex = parameters.params;
  for (const ParameterEntry& e : parameters.free_parameters()) names_.push_back(e.name);
}

std::array<double, 2> EpisodeObjective::evaluate(const std::vector<double>& x) const {
  ScenarioSpec spec = scenario_;
  set_parameters(spec.controller.reflex.reflex, names_, x);
  std::unique_ptr<sim::Controller> controller = make_controller(spec);
  const sim::EpisodeResult result = sim::run_episode(spec.episode, *controller);
  return {result.summary.fitness.F1, result.summary.fitness.F2};
}

}  // namespace felis::scenarios
