// Matsuoka half-centre oscillator: parameters and closed-form facts about them
// (Matsuoka 1985, 1987, 2011; see /work/shared/reference/neuromechanics.md section 3).
//
//   tau * dx_i/dt = c - x_i - b * v_i - a * y_j + s_i     (j = the other neuron of the pair)
//   T   * dv_i/dt = y_i - v_i
//   y_i = max(0, x_i)
//
// s_i collects the inter-leg coupling and sensory feedback inputs (see rhythm_generator.hpp).
#pragma once

namespace felis::neural {

struct MatsuokaParams {
  double tau = 0.05;  // s, membrane (rise) time constant of x. Default: reference section 3.
  double T = 0.6;     // s, adaptation (fatigue) time constant of v. Default: reference section 3.
  double a = 2.0;     // -, mutual inhibition weight between flexor and extensor. Default: ref.
  double b = 2.5;     // -, self-inhibition (adaptation) weight. Default: reference section 3.
  double c = 1.0;     // -, tonic drive; scales the amplitude only, not the period. Default: ref.
};

// True when the free half-centre oscillates: 1 + tau/T < a < 1 + b (Matsuoka 1985/2011).
bool matsuoka_oscillates(const MatsuokaParams& p);

// Matsuoka (2011) approximate natural angular frequency (rad/s):
//   omega_n = (1/T) * sqrt(((tau + T) * b - tau * a) / (tau * a)).
// It is an estimate: it runs about 14 % short of the simulated period at tau/T = 1/12 and about 1 %
// at tau/T = 1/2 (reference section 3).
double matsuoka2011_angular_frequency(const MatsuokaParams& p);

// 2 pi / matsuoka2011_angular_frequency(p), in s.
double matsuoka2011_period(const MatsuokaParams& p);

}  // namespace felis::neural
