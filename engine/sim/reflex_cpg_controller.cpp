#include "engine/sim/reflex_cpg_controller.hpp"

#include "engine/sim/timeseries_columns.hpp"

namespace felis::sim {

neural::PatternFormationParams pattern_params(const ReflexCpgSpec& spec) {
  neural::PatternFormationParams p = spec.pattern;
  const reflex::ControllerParams& r = spec.reflex;
  p.hindlimb.phi = {r.phi_1_H, r.phi_2_H};
  p.hindlimb.psi = {r.psi_1_H, r.psi_2_H};
  p.forelimb.phi = {r.phi_1_F, r.phi_2_F};
  p.forelimb.psi = {r.psi_1_F, r.psi_2_F};
  return p;
}

ReflexCpgController::ReflexCpgController(muscle::MuscleSetSpec muscles, const ReflexCpgSpec& spec)
    : MuscleDrivenController(std::move(muscles), spec.initial_stimulation),
      spec_(spec),
      rhythm_(spec.rhythm),
      pattern_(pattern_params(spec)),
      stance_(spec.reflex, spec.body_weight),
      swing_gates_(spec.reflex),
      phase_clock_(spec.reflex.options.stance_sweep_early_stance) {
  for (int i = 0; i < muscle::kNumMuscles; ++i) {
    inputs_.optimal_length[i] = this->muscles().spec().muscles[i].params.l_opt;
    inputs_.max_force[i] = this->muscles().spec().muscles[i].params.f_max;
  }
  inputs_.descending_drive = spec.rhythm.neuron.c;
}

void ReflexCpgController::reset_controller(const body::Sensors&) {
  // The muscles were just set to static equilibrium at the start posture (the model's standing
  // angles): their fibre lengths are the standing reference of options.stretch_reference.
  for (int i = 0; i < muscle::kNumMuscles; ++i) inputs_.standing_length[i] = muscles().l_ce(i);
  rhythm_.reset();
  pattern_.reset();
  reflex_.reset();  // rebuilt, with fresh delay lines, at the first step
  stance_.reset();
  swing_gates_.reset();
  phase_clock_.reset();
  have_attitude_ = false;
}

void ReflexCpgController::compute_stimulations(const body::Sensors& sensors, double dt,
                                               Stimulations& out) {
  if (!reflex_)
    reflex_ = std::make_unique<reflex::ReflexController>(spec_.reflex, spec_.body_weight, dt);
  const std::array<bool, 4>& stance = stance_.update(sensors.foot_force);
  std::array<double, 4> contact{};
  for (int leg = 0; leg < 4; ++leg) contact[leg] = stance[leg] ? 1.0 : 0.0;
  rhythm_.step(dt, contact);

  std::array<double, 4> load{};  // [body weight], for swing_onset_gate = unload
  for (int leg = 0; leg < 4; ++leg) load[leg] = sensors.foot_force[leg] / spec_.body_weight;
  inputs_.stance = swing_gates_.update(stance, rhythm_.outputs(), sensors.time, load);
  pattern_.step(dt, reflex::pattern_formation_drive(
                        rhythm_.outputs(), inputs_.stance, spec_.reflex.options.pf_onset,
                        spec_.reflex.pf_stance_drive_F, spec_.reflex.pf_stance_drive_H));
  inputs_.stance_progress = phase_clock_.update(sensors.time, rhythm_.outputs(), inputs_.stance);
  inputs_.swing_progress = phase_clock_.swing_progress();
  inputs_.landing = swing_gates_.landing();
  inputs_.ground_force = sensors.foot_force;
  // Rates by difference of successive samples (0 at the first one).
  inputs_.torso_roll_rate = have_attitude_ ? (sensors.torso_roll - inputs_.torso_roll) / dt : 0.0;
  inputs_.torso_pitch_rate =
      have_attitude_ ? (sensors.torso_pitch - inputs_.torso_pitch) / dt : 0.0;
  have_attitude_ = true;
  inputs_.torso_roll = sensors.torso_roll;
  inputs_.torso_pitch = sensors.torso_pitch;
  inputs_.torso_sink_rate = -sensors.torso_velocity[2];
  for (int i = 0; i < muscle::kNumMuscles; ++i) {
    inputs_.fibre_length[i] = muscles().l_ce(i);
    inputs_.muscle_force[i] = muscles().force(i);
    inputs_.fibre_velocity[i] = muscles().v_ce(i);
  }
  for (int leg = 0; leg < 4; ++leg) {
    inputs_.Y[leg] = {pattern_.Y(leg, 0), pattern_.Y(leg, 1)};
    inputs_.rg_output[leg] = rhythm_.outputs()[leg];
  }
  out = reflex_->step(inputs_);
}

std::vector<std::string> ReflexCpgController::controller_channel_names() const {
  return columns::per_leg({"rg", "pf1", "pf2", "swing_law"});
}

void ReflexCpgController::controller_channel_values(std::vector<double>& out) const {
  out.clear();
  for (int leg = 0; leg < 4; ++leg) {
    out.push_back(rhythm_.output(leg));
    out.push_back(pattern_.Y(leg, 0));
    out.push_back(pattern_.Y(leg, 1));
    out.push_back(inputs_.stance[leg] ? 0.0 : 1.0);
  }
}

}  // namespace felis::sim
