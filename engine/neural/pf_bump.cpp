#include "engine/neural/pf_bump.hpp"

#include <cmath>

namespace felis::neural {

double pf_bump_centre(double phi) { return (30.0 - phi) / 30.0; }  // eq 1, mu

double pf_bump_relative_width(double psi) { return psi / 50.0; }  // eq 1, w

double pf_bump(double pf, double mu, double w) {
  const double half_width = mu * w;
  if (!(half_width > 0.0)) return 0.0;
  const double r = std::fabs(pf - mu) / half_width;
  return std::exp(std::log(0.5) * r * r * r);  // eq 1
}

PfHalfHeightWindow pf_half_height_window(double mu, double w) {
  return {mu * (1.0 - w), mu * (1.0 + w)};
}

}  // namespace felis::neural
