// The paper's controller (sections II-III): per leg a Matsuoka rhythm generator (coupled across
// legs) drives two pattern-formation neurons whose outputs Y time the swing bursts; each leg's
// muscles follow the stance laws (eqs 8-11, 16-21) or the swing laws (eqs 12-15, 22-27) as its own
// foot's loading says. Records `<leg>_rg`, `<leg>_pf1`, `<leg>_pf2`, `<leg>_swing_law`.
#pragma once

#include <memory>

#include "engine/neural/pattern_formation.hpp"
#include "engine/neural/rhythm_generator.hpp"
#include "engine/reflex/reflex_controller.hpp"
#include "engine/reflex/rg_phase_clock.hpp"
#include "engine/reflex/stance_detector.hpp"
#include "engine/reflex/swing_gate.hpp"
#include "engine/sim/muscle_driven_controller.hpp"

namespace felis::sim {

struct ReflexCpgSpec {
  reflex::ControllerParams reflex;         // Table I + baselines + reading options
  neural::RhythmNetworkSpec rhythm;        // neuron, coupling (gait), time scale, feedback
  neural::PatternFormationParams pattern;  // phi/psi are overwritten from `reflex`
  double body_weight = 39.2;               // N, m g (force feedback is per body weight)
  double initial_stimulation = 0.05;
};

// The PF parameters the controller runs: spec.pattern with phi/psi taken from spec.reflex.
neural::PatternFormationParams pattern_params(const ReflexCpgSpec& spec);

class ReflexCpgController final : public MuscleDrivenController {
 public:
  ReflexCpgController(muscle::MuscleSetSpec muscles, const ReflexCpgSpec& spec);
  const std::array<bool, 4>* stance_flags() const override { return &stance_.stance(); }
  // The parts' state after the latest update (read by `felis bench` to replay each part alone).
  const neural::RhythmGenerator& rhythm() const { return rhythm_; }
  const reflex::ReflexInputs& reflex_inputs() const { return inputs_; }

 private:
  void compute_stimulations(const body::Sensors& sensors, double dt, Stimulations& out) override;
  void reset_controller(const body::Sensors& sensors) override;
  std::vector<std::string> controller_channel_names() const override;
  void controller_channel_values(std::vector<double>& out) const override;

  ReflexCpgSpec spec_;
  neural::RhythmGenerator rhythm_;
  neural::PatternFormation pattern_;
  std::unique_ptr<reflex::ReflexController> reflex_;  // built at the first step (needs dt)
  reflex::LegStanceDetectors stance_;
  reflex::LegSwingGates swing_gates_;
  reflex::RgPhaseClock phase_clock_;  // the stance sweep's and the swing reach's clock
  reflex::ReflexInputs inputs_;
  bool have_attitude_ = false;  // inputs_ holds a previous roll/pitch sample
};

}  // namespace felis::sim
