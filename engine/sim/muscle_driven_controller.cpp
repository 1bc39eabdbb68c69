#include "engine/sim/muscle_driven_controller.hpp"

namespace felis::sim {

MuscleDrivenController::MuscleDrivenController(muscle::MuscleSetSpec muscles,
                                               double initial_stimulation)
    : muscles_(std::move(muscles)), initial_stimulation_(initial_stimulation) {
  stim_.fill(initial_stimulation);
}

void MuscleDrivenController::reset(const body::Sensors& sensors) {
  muscles_.init(sensors.joint_angle.data(), initial_stimulation_);
  stim_.fill(initial_stimulation_);
  reset_controller(sensors);
}

void MuscleDrivenController::update(const body::Sensors& sensors, double dt,
                                    JointTorques& torques) {
  compute_stimulations(sensors, dt, stim_);
  torques.fill(0.0);
  muscles_.step(dt, stim_.data(), sensors.joint_angle.data(), torques.data());
}

std::vector<std::string> MuscleDrivenController::channel_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < muscle::kNumMuscles; ++i) {
    const std::string m = muscle::muscle_full_name(i);
    names.push_back(m + "_stim");
    names.push_back(m + "_act");
    names.push_back(m + "_force");
    names.push_back(m + "_l_ce_norm");
  }
  const std::vector<std::string> extra = controller_channel_names();
  names.insert(names.end(), extra.begin(), extra.end());
  return names;
}

void MuscleDrivenController::channel_values(std::vector<double>& out) const {
  out.clear();
  for (int i = 0; i < muscle::kNumMuscles; ++i) {
    out.push_back(muscles_.stim(i));
    out.push_back(muscles_.act(i));
    out.push_back(muscles_.force(i));
    out.push_back(muscles_.l_ce_norm(i));
  }
  controller_channel_values(extra_);
  out.insert(out.end(), extra_.begin(), extra_.end());
}

void MuscleDrivenController::stimulations(std::vector<double>& out) const {
  out.assign(stim_.begin(), stim_.end());
}

}  // namespace felis::sim
