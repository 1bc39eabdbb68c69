// Rhythm generator (RG): four coupled Matsuoka half-centre oscillators, one per leg (LF, RF, LH,
// RH). Each leg has a flexor (swing) neuron and an extensor (stance) neuron:
//
//   tau dx_f/dt = c - x_f - b v_f - a y_e + sum_j W_ij y_f,j + sum_j C_ij y_e,j - k_fb g_i
//   tau dx_e/dt = c - x_e - b v_e - a y_f + sum_j W_ij y_e,j + sum_j C_ij y_f,j + k_fb g_i
//   T   dv_k/dt = y_k - v_k,   y_k = max(0, x_k)
//
// with tau, T divided by time_scale, W = same_type_coupling, C = cross_type_coupling, g_i the foot
// contact in [0, 1] and k_fb = feedback_gain (see rhythm_network_spec.hpp). The extensor bias
// beta = extensor_bias adds - beta c to the flexor equation and + beta c to the extensor equation
// (beta > 0 lengthens the extensor phase; 0 by default). The leg's RG output is
// y_f - y_e: positive while the flexor (swing) neuron dominates; its upward zero crossing is the
// phase origin of the leg.
//
// Integration: classical 4th-order Runge-Kutta with the inputs (foot contact) held over the step;
// a step longer than 0.2 tau / time_scale is split into equal sub-steps, so dt = 1 ms and 5 ms are
// both well inside RK4's stability region (dt / tau = 0.02 and 0.1 at the default tau).
#pragma once

#include <array>
#include <memory>

#include "engine/neural/legs.hpp"
#include "engine/neural/rhythm_network_spec.hpp"

namespace felis::neural {

// State of one leg's half-centre (all dimensionless).
struct HalfCentreState {
  double x_flexor = 0.0;    // membrane state of the flexor neuron
  double x_extensor = 0.0;  // membrane state of the extensor neuron
  double v_flexor = 0.0;    // adaptation state of the flexor neuron
  double v_extensor = 0.0;  // adaptation state of the extensor neuron
};

struct FreeLimitCycle;  // rhythm_generator.cpp

class RhythmGenerator {
 public:
  explicit RhythmGenerator(const RhythmNetworkSpec& spec);

  // Back to the deterministic start (spec.initial_phase_lag on the free limit cycle), time 0.
  void reset();

  // Advances the network by dt (s) with foot contact g_i in [0, 1] per leg (values are clamped).
  void step(double dt, const std::array<double, kNumLegs>& foot_contact);
  // Advances the network by dt with no foot contact (pure CPG).
  void step(double dt);

  double output(int leg) const;                  // y_f - y_e of the leg: > 0 flexor (swing) burst
  double flexor(int leg) const;                  // y_f = max(0, x_f) of the leg
  double extensor(int leg) const;                // y_e = max(0, x_e) of the leg
  std::array<double, kNumLegs> outputs() const;  // output(leg) for all legs
  const HalfCentreState& state(int leg) const { return state_[leg]; }
  double time() const { return time_; }  // s since reset()
  const RhythmNetworkSpec& spec() const { return spec_; }

  // Limit-cycle state of the uncoupled, feedback-free oscillator at `phase` cycles after its
  // upward zero crossing of y_f - y_e (used for the deterministic start; exposed for tests).
  HalfCentreState free_limit_cycle_state(double phase) const;
  // Period (s) of the uncoupled oscillator as measured on the start-up limit cycle; 0 if the
  // neuron parameters do not oscillate.
  double free_period() const { return free_period_; }

 private:
  using NetworkState = std::array<HalfCentreState, kNumLegs>;
  NetworkState derivative(const NetworkState& s, const std::array<double, kNumLegs>& g) const;
  void rk4_step(double h, const std::array<double, kNumLegs>& g);

  RhythmNetworkSpec spec_;
  double tau_ = 0.0;  // s, tau / time_scale
  double T_ = 0.0;    // s, T / time_scale
  NetworkState state_{};
  double time_ = 0.0;
  double free_period_ = 0.0;
  double cycle_sample_dt_ = 0.0;
  // One period, sampled every cycle_sample_dt_; shared by every generator of the same neuron.
  std::shared_ptr<const FreeLimitCycle> free_cycle_;
};

}  // namespace felis::neural
