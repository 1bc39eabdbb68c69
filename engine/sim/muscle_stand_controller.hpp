// Test harness, not the paper's controller: simple per-muscle reflexes with which the cat stands on
// its muscles alone. It proves the muscles are strong enough and their signs right.
//   S_i = S0_i + G_F * F_i / F_max,i  (stance supporters only: positive force feedback)
//             + G_l * (l_CE,i / l_opt,i - l_ref,i)   (stretch reflex, every muscle; l_ref,i is the
//                                                    normalised fibre length at the start)
//             + G_v * v_CE,i / (v_max,i l_opt,i)   (its velocity part, which damps the loop)
// clipped to [0.01, 1]. With G_F < 1 the force loop settles at A = S0 / (1 - G_F) under load.
#pragma once

#include "engine/sim/muscle_driven_controller.hpp"

namespace felis::sim {

struct MuscleStandGains {
  double supporter_baseline = 0.15;  // S0 of SF, EE, WF, VA, BFA (the stance supporters)
  double other_baseline = 0.05;      // S0 of every other muscle
  double force_feedback = 0.5;       // G_F, supporters only
  double stretch = 25.0;             // G_l per unit of l_CE / l_opt
  double stretch_velocity = 40.0;    // G_v per unit of v_CE / (v_max l_opt)
};

class MuscleStandController final : public MuscleDrivenController {
 public:
  MuscleStandController(muscle::MuscleSetSpec muscles, const MuscleStandGains& gains);

 private:
  void compute_stimulations(const body::Sensors& sensors, double dt, Stimulations& out) override;
  void reset_controller(const body::Sensors& sensors) override;

  MuscleStandGains gains_;
  std::array<bool, muscle::kNumMuscles> supporter_{};
  std::array<double, muscle::kNumMuscles> reference_length_{};
};

}  // namespace felis::sim
