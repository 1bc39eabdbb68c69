// ControllerSpec -> a ready sim::Controller.
#pragma once

#include <memory>

#include "engine/sim/controller.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

std::unique_ptr<sim::Controller> make_controller(const ScenarioSpec& spec);

}  // namespace felis::scenarios
