#include "engine/reflex/low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace felis::reflex {
namespace {

TEST(LowPass, ZeroTauPassesThrough) {
  LowPass filter(0.0, 0.001);
  EXPECT_DOUBLE_EQ(filter.step(1.5), 1.5);
  EXPECT_DOUBLE_EQ(filter.step(-2.0), -2.0);
  EXPECT_DOUBLE_EQ(filter.gain(), 1.0);
}

TEST(LowPass, StepResponseIsTheExponentialOfTheOdeAtEverySample) {
  // dy/dt = (x - y)/tau with y(0) = 0 and x = 1 from t = 0 gives y(t) = 1 - e^{-t/tau}; the
  // filter primed with 0 and fed 1 must sit on that curve at t = k dt (exact for a held input).
  const double tau = 0.01, dt = 0.001;
  LowPass filter(tau, dt);
  EXPECT_DOUBLE_EQ(filter.step(0.0), 0.0);  // primes at 0
  for (int k = 1; k <= 50; ++k) EXPECT_NEAR(filter.step(1.0), 1.0 - std::exp(-k * dt / tau), 1e-12);
}

TEST(LowPass, PrimesWithTheFirstInputAndResets) {
  LowPass filter(0.02, 0.001);
  EXPECT_DOUBLE_EQ(filter.step(3.0), 3.0);
  EXPECT_DOUBLE_EQ(filter.step(3.0), 3.0);  // a constant input stays put: no start-up transient
  filter.reset();
  EXPECT_DOUBLE_EQ(filter.step(-1.0), -1.0);
}

TEST(LowPass, AttenuatesAnAlternatingInputByTheHandComputedFactor) {
  // x_k = (-1)^k: in steady state y alternates +-A with A = alpha / (2 - alpha) (from
  // y_{k+1} = (1 - alpha) y_k + alpha x_{k+1} with y_{k+1} = -y_k). tau = 10 ms, dt = 1 ms:
  // alpha = 1 - e^{-0.1} = 0.0951626, A = 0.0499584.
  LowPass filter(0.01, 0.001);
  double y = 0.0;
  filter.step(0.0);
  for (int k = 1; k <= 400; ++k) y = filter.step(k % 2 ? 1.0 : -1.0);
  const double alpha = 1.0 - std::exp(-0.1);
  EXPECT_NEAR(std::abs(y), alpha / (2.0 - alpha), 1e-9);
  EXPECT_NEAR(alpha / (2.0 - alpha), 0.0499584, 1e-6);
}

TEST(LowPass, RefusesNegativeTauAndNonPositiveDt) {
  EXPECT_THROW(LowPass(-0.001, 0.001), std::invalid_argument);
  EXPECT_THROW(LowPass(0.01, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace felis::reflex
