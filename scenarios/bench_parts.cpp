#include "scenarios/bench_parts.hpp"

#include <memory>
#include <stdexcept>

#include "engine/body/cat_body.hpp"
#include "engine/muscle/muscle_set.hpp"
#include "engine/neural/pattern_formation.hpp"
#include "engine/neural/rhythm_generator.hpp"
#include "engine/reflex/stance_detector.hpp"
#include "engine/reflex/swing_gate.hpp"
#include "engine/sim/reflex_cpg_controller.hpp"
#include "scenarios/controller_factory.hpp"

namespace felis::scenarios {

StepRecording record_full_run(const ScenarioSpec& spec, long steps) {
  const body::WorldSpec& world = spec.episode.world;
  body::CatBody cat(spec.episode.model, world);
  std::unique_ptr<sim::Controller> controller = make_controller(spec);
  const auto* reflex = dynamic_cast<const sim::ReflexCpgController*>(controller.get());
  controller->reset(cat.sensors());
  StepRecording r;
  r.torques.reserve(steps);
  r.sensors.reserve(steps);
  sim::JointTorques torques{};
  std::vector<double> stim;
  for (long i = 0; i < steps; ++i) {
    r.sensors.push_back(cat.sensors());
    controller->update(cat.sensors(), world.timestep, torques);
    r.torques.push_back(torques);
    controller->stimulations(stim);
    if (stim.size() == muscle::kNumMuscles) {
      sim::Stimulations s{};
      for (int m = 0; m < muscle::kNumMuscles; ++m) s[m] = stim[m];
      r.stimulations.push_back(s);
    }
    if (reflex) {
      std::array<double, 4> contact{};
      for (int leg = 0; leg < 4; ++leg) contact[leg] = (*reflex->stance_flags())[leg] ? 1.0 : 0.0;
      r.contact.push_back(contact);
      r.rg_output.push_back(reflex->rhythm().outputs());
      r.reflex_inputs.push_back(reflex->reflex_inputs());
    }
    cat.set_joint_torques(torques);
    cat.step();
  }
  return r;
}

double replay_physics(const ScenarioSpec& spec, const StepRecording& r) {
  body::CatBody cat(spec.episode.model, spec.episode.world);
  for (const sim::JointTorques& t : r.torques) {
    cat.set_joint_torques(t);
    cat.step();
  }
  return cat.sensors().torso_position[0];
}

double run_controller_alone(const ScenarioSpec& spec, const StepRecording& r) {
  std::unique_ptr<sim::Controller> controller = make_controller(spec);
  if (r.sensors.empty()) return 0.0;
  controller->reset(r.sensors.front());
  sim::JointTorques torques{};
  double sum = 0.0;
  for (const body::Sensors& s : r.sensors) {
    controller->update(s, spec.episode.world.timestep, torques);
    sum += torques[0];
  }
  return sum;
}

double run_muscles(const ScenarioSpec& spec, const StepRecording& r) {
  if (!spec.muscles || r.stimulations.empty()) return 0.0;
  muscle::MuscleSet muscles(*spec.muscles);
  muscles.init(r.sensors.front().joint_angle.data(), r.stimulations.front().data());
  const double dt = spec.episode.world.timestep;
  double sum = 0.0;
  for (long i = 0; i < r.steps(); ++i) {
    sim::JointTorques torques{};
    muscles.step(dt, r.stimulations[i].data(), r.sensors[i].joint_angle.data(), torques.data());
    sum += torques[0];
  }
  return sum;
}

double run_rhythm_generator(const ScenarioSpec& spec, const StepRecording& r) {
  neural::RhythmGenerator rhythm(spec.controller.reflex.rhythm);
  const double dt = spec.episode.world.timestep;
  double sum = 0.0;
  for (const std::array<double, 4>& contact : r.contact) {
    rhythm.step(dt, contact);
    sum += rhythm.output(0);
  }
  return sum;
}

double run_pattern_formation(const ScenarioSpec& spec, const StepRecording& r) {
  neural::PatternFormation pattern(sim::pattern_params(spec.controller.reflex));
  const double dt = spec.episode.world.timestep;
  double sum = 0.0;
  for (const std::array<double, 4>& rg : r.rg_output) {
    pattern.step(dt, rg);
    sum += pattern.Y(0, 0);
  }
  return sum;
}

double run_reflex_layer(const ScenarioSpec& spec, const StepRecording& r) {
  if (r.reflex_inputs.empty()) return 0.0;
  const sim::ReflexCpgSpec& c = spec.controller.reflex;
  reflex::LegStanceDetectors stance(c.reflex, c.body_weight);
  reflex::LegSwingGates gates(c.reflex);
  reflex::ReflexController laws(c.reflex, c.body_weight, spec.episode.world.timestep);
  double sum = 0.0;
  for (long i = 0; i < r.steps(); ++i) {
    const std::array<bool, 4>& loaded = stance.update(r.sensors[i].foot_force);
    const std::array<bool, 4>& law = gates.update(loaded, r.rg_output[i], r.sensors[i].time);
    sum += law[0] ? 1.0 : 0.0;
    sum += laws.step(r.reflex_inputs[i])[0];
  }
  return sum;
}

}  // namespace felis::scenarios
