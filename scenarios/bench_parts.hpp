// The walking cat's step taken apart for `felis bench` and bench/: one untimed run of the full
// controller records what every part of it read at every step, so that each part (muscles, RG,
// PF, reflex layer) and the physics alone can then be replayed and timed on exactly that motion.
#pragma once

#include <array>
#include <vector>

#include "engine/body/sensors.hpp"
#include "engine/reflex/reflex_controller.hpp"
#include "engine/sim/controller.hpp"
#include "engine/sim/muscle_driven_controller.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

struct StepRecording {
  std::vector<sim::JointTorques> torques;       // the controller's output (replayed on the physics)
  std::vector<body::Sensors> sensors;           // what the controller read
  std::vector<sim::Stimulations> stimulations;  // the muscles' input (muscle controllers)
  // Reflex controller only (empty otherwise):
  std::vector<std::array<double, 4>> contact;    // the RG's foot-contact input
  std::vector<std::array<double, 4>> rg_output;  // the PF's and swing gates' input
  std::vector<reflex::ReflexInputs> reflex_inputs;
  long steps() const { return static_cast<long>(torques.size()); }
};

// Runs the scenario's controller on the body for `steps` physics steps and records every step.
StepRecording record_full_run(const ScenarioSpec& spec, long steps);

// Each function runs one part over the whole recording once, from a fresh start, and returns a
// value derived from its outputs (keep it alive so that the work is not optimised away).
double replay_physics(const ScenarioSpec& spec, const StepRecording& r);  // torques -> body
double run_controller_alone(const ScenarioSpec& spec,
                            const StepRecording& r);                   // sensors -> torques
double run_muscles(const ScenarioSpec& spec, const StepRecording& r);  // stimulations -> torques
double run_rhythm_generator(const ScenarioSpec& spec, const StepRecording& r);   // contact -> RG
double run_pattern_formation(const ScenarioSpec& spec, const StepRecording& r);  // RG -> Y
// Stance detection, swing gates, delay lines and the reflex laws (the afferents -> stimulations).
double run_reflex_layer(const ScenarioSpec& spec, const StepRecording& r);

}  // namespace felis::scenarios
