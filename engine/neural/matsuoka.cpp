#include "engine/neural/matsuoka.hpp"

#include <algorithm>
#include <cmath>

namespace felis::neural {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

bool matsuoka_oscillates(const MatsuokaParams& p) {
  return p.a > 1.0 + p.tau / p.T && p.a < 1.0 + p.b;
}

double matsuoka2011_angular_frequency(const MatsuokaParams& p) {
  const double radicand = ((p.tau + p.T) * p.b - p.tau * p.a) / (p.tau * p.a);
  return std::sqrt(std::max(0.0, radicand)) / p.T;
}

double matsuoka2011_period(const MatsuokaParams& p) {
  return 2.0 * kPi / matsuoka2011_angular_frequency(p);
}

}  // namespace felis::neural
