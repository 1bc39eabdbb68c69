#include "scenarios/controller_factory.hpp"

#include <stdexcept>

#include "engine/sim/posture_controller.hpp"

namespace felis::scenarios {

std::unique_ptr<sim::Controller> make_controller(const ScenarioSpec& spec) {
  const ControllerSpec& c = spec.controller;
  if (c.type == "posture")
    return std::make_unique<sim::PostureController>(spec.episode.model, c.posture);
  if (c.type == "none") return std::make_unique<sim::PassiveController>();
  if (c.type == "muscle_stand")
    return std::make_unique<sim::MuscleStandController>(*spec.muscles, c.muscle_stand);
  if (c.type == "reflex")
    return std::make_unique<sim::ReflexCpgController>(*spec.muscles, c.reflex);
  throw std::invalid_argument("unknown controller type '" + c.type + "'");
}

}  // namespace felis::scenarios
