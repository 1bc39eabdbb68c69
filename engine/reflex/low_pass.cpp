#include "engine/reflex/low_pass.hpp"

#include <cmath>
#include <stdexcept>

namespace felis::reflex {

LowPass::LowPass(double tau_seconds, double dt_seconds) {
  if (!(tau_seconds >= 0.0)) throw std::invalid_argument("LowPass: tau must be >= 0");
  if (!(dt_seconds > 0.0)) throw std::invalid_argument("LowPass: dt must be > 0");
  alpha_ = tau_seconds > 0.0 ? 1.0 - std::exp(-dt_seconds / tau_seconds) : 1.0;
}

double LowPass::step(double value) {
  if (alpha_ == 1.0) return value;  // tau = 0: bit-exact pass-through (x + (v - x) may round)
  if (!primed_) {
    state_ = value;
    primed_ = true;
    return state_;
  }
  state_ += alpha_ * (value - state_);
  return state_;
}

}  // namespace felis::reflex
