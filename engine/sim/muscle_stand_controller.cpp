#include "engine/sim/muscle_stand_controller.hpp"

#include <algorithm>
#include <string>

namespace felis::sim {

MuscleStandController::MuscleStandController(muscle::MuscleSetSpec muscles,
                                             const MuscleStandGains& gains)
    : MuscleDrivenController(std::move(muscles), gains.other_baseline), gains_(gains) {
  for (int i = 0; i < muscle::kNumMuscles; ++i) {
    const std::string name = muscle::muscle_short_name(i);
    supporter_[i] = name == "SF" || name == "EE" || name == "WF" || name == "VA" || name == "BFA";
  }
}

void MuscleStandController::reset_controller(const body::Sensors&) {
  for (int i = 0; i < muscle::kNumMuscles; ++i) reference_length_[i] = muscles().l_ce_norm(i);
}

void MuscleStandController::compute_stimulations(const body::Sensors&, double, Stimulations& out) {
  const muscle::MuscleSet& m = muscles();
  for (int i = 0; i < muscle::kNumMuscles; ++i) {
    const double f_max = m.spec().muscles[i].params.f_max;
    double s = supporter_[i]
                   ? gains_.supporter_baseline + gains_.force_feedback * m.force(i) / f_max
                   : gains_.other_baseline;
    s += gains_.stretch * (m.l_ce_norm(i) - reference_length_[i]) +
         gains_.stretch_velocity * m.v_ce_norm(i);
    out[i] = std::clamp(s, 0.01, 1.0);
  }
}

}  // namespace felis::sim
