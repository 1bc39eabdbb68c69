// Stance and swing shaped apart: the extensor bias of the rhythm generator (RhythmNetworkSpec::
// extensor_bias) and the extensor-phase fraction of the cycle that it gives. The fraction does not
// depend on time_scale (every time constant scales together) nor on the drive c alone (the
// equations are positively homogeneous in c and beta c), so a bias found at one period holds at
// any period that time_scale_for_period() then sets.
#pragma once

#include "engine/neural/rhythm_network_spec.hpp"

namespace felis::neural {

// Fraction of LH's settled cycle in the extensor phase (y_f - y_e <= 0), from the interpolated
// zero crossings of its output, simulated without foot contact at dt = 1 ms for settle_time and
// then measure_time (s); 0 if it does not oscillate.
double settled_extensor_fraction(const RhythmNetworkSpec& spec, double settle_time = 20.0,
                                 double measure_time = 10.0);

// The extensor_bias (|beta| < 1) that gives `spec` (its own extensor_bias ignored) the settled
// extensor fraction `fraction` within `tolerance`, by bisection (the fraction rises with beta;
// 0.5 gives beta = 0 exactly). Throws std::invalid_argument for a fraction outside (0, 1) and
// std::runtime_error when no bias reaches it while the network still oscillates.
double extensor_bias_for_fraction(const RhythmNetworkSpec& spec, double fraction,
                                  double tolerance = 1e-3);

}  // namespace felis::neural
