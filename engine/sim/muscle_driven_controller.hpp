// Base of every controller whose actuators are muscles: a subclass computes the 20 stimulations,
// this class steps the muscles and turns their forces into joint torques. Records per muscle
// `<leg>_<muscle>_stim`, `_act`, `_force`.
#pragma once

#include <array>

#include "engine/muscle/muscle_set.hpp"
#include "engine/sim/controller.hpp"

namespace felis::sim {

using Stimulations = std::array<double, muscle::kNumMuscles>;

class MuscleDrivenController : public Controller {
 public:
  explicit MuscleDrivenController(muscle::MuscleSetSpec muscles, double initial_stimulation = 0.01);

  void reset(const body::Sensors& sensors) final;
  void update(const body::Sensors& sensors, double dt, JointTorques& torques) final;
  std::vector<std::string> channel_names() const final;
  void channel_values(std::vector<double>& out) const final;
  void stimulations(std::vector<double>& out) const final;

  const muscle::MuscleSet& muscles() const { return muscles_; }

 protected:
  // The stimulation of every muscle for the coming step (flat order LF[SF SE EF EE WF WE], RF,
  // LH[IP BFA BFP VA], RH). Muscle state is that of the previous step.
  virtual void compute_stimulations(const body::Sensors& sensors, double dt, Stimulations& out) = 0;
  virtual void reset_controller(const body::Sensors& sensors) = 0;
  // Extra channels of the subclass (appended after the muscle channels).
  virtual std::vector<std::string> controller_channel_names() const { return {}; }
  virtual void controller_channel_values(std::vector<double>& out) const {}

 private:
  muscle::MuscleSet muscles_;
  double initial_stimulation_;
  Stimulations stim_{};
  mutable std::vector<double> extra_;  // scratch for the subclass channels
};

}  // namespace felis::sim
