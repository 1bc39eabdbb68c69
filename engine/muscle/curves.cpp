#include "engine/muscle/curves.hpp"

namespace felis::muscle {

double force_velocity_asymptote(const CurveParams& p) {
  const double N = p.eccentric_enhancement;
  return N + (N - 1.0) / (p.lengthening_shape * p.shortening_curvature);
}

bool curve_params_valid(const CurveParams& p) {
  return p.width > 0.0 && p.width < 1.0 && p.log_residual < 0.0 && p.shortening_curvature > 0.0 &&
         p.eccentric_enhancement > 1.0 && p.lengthening_shape > 0.0 &&
         p.tendon_reference_strain > 0.0 && p.lengthening_velocity_cap > 0.0;
}

}  // namespace felis::muscle
