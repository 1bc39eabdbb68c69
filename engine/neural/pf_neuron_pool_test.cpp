#include "engine/neural/pf_neuron_pool.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace felis::neural {
namespace {

constexpr double kCycle = 0.005;

TEST(PfNeuronPool, FirstTwoCyclesByHand) {
  PatternFormationParams p;
  p.threshold = 0.2;
  p.refractory_drop = 0.4;
  p.gamma_ref = 0.5;
  p.gamma_syn = 0.3;
  PfNeuronPool pool(p);
  // Cycle 1 from rest: h = tanh(0 + 0.5 + 0) >= 0.2, so it fires.
  pool.update(kCycle, {0.5, 0.5});
  const double h1 = std::tanh(0.5);
  EXPECT_NEAR(pool.neuron(0).h, h1, 1e-12);
  EXPECT_TRUE(pool.neuron(0).spike);
  // Cycle 2: h_ref = 0.5 * 0 - 0.4 (eq 7); h_syn = 0.3 * h1 (eq 5, previous state);
  // h = tanh(0.3 h1 + 0.5 - 0.4) = tanh(0.2386) = 0.234 >= 0.2: fires again.
  pool.update(2 * kCycle, {0.5, 0.5});
  EXPECT_NEAR(pool.neuron(0).h_ref, -0.4, 1e-12);
  EXPECT_NEAR(pool.neuron(0).h_syn, 0.3 * h1, 1e-12);
  EXPECT_NEAR(pool.neuron(0).h, std::tanh(0.3 * h1 + 0.1), 1e-12);
  EXPECT_TRUE(pool.neuron(0).spike);
  // Eq 6 after the first spike at 5 ms, seen at 10 ms: exp(-0.005 / tau_psp).
  EXPECT_NEAR(pool.neuron(0).h_psp, std::exp(-kCycle / p.tau_psp), 1e-12);
}

TEST(PfNeuronPool, RefractoryIntervalDerivedFromEq7) {
  // gamma_syn = 0: a spike needs ext + h_ref >= atanh(Theta) = 0.2027. After a spike h_ref goes
  // -2, -1, -0.5, -0.25 (R = 2, gamma_ref = 0.5, then one more -R at the next spike), and with
  // ext = 0.6 only -0.25 passes: 0.35 >= 0.2027 but 0.1 < 0.2027. Every interval is 4 cycles.
  PatternFormationParams p;
  p.threshold = 0.2;
  p.refractory_drop = 2.0;
  p.gamma_ref = 0.5;
  p.gamma_syn = 0.0;
  PfNeuronPool pool(p);
  std::vector<int> spikes;
  for (int k = 1; k <= 200; ++k) {
    pool.update(k * kCycle, {0.6, 0.6});
    if (pool.neuron(0).spike) spikes.push_back(k);
  }
  ASSERT_GT(spikes.size(), 10u);
  EXPECT_EQ(spikes.front(), 1);
  for (std::size_t n = 1; n < spikes.size(); ++n) EXPECT_EQ(spikes[n] - spikes[n - 1], 4);
}

TEST(PfNeuronPool, NoTwoSpikesCloserThanTheRefractoryBound) {
  // With eq 5's self term bounded by gamma_syn * |h| < gamma_syn, a spike m cycles after the
  // previous one needs -R gamma_ref^(m-1) + ext + gamma_syn > atanh(Theta) (eq 7: h_ref <=
  // -R gamma_ref^(m-1)). The smallest such m is a lower bound on every interval.
  PatternFormationParams p;
  p.threshold = 0.3;
  p.refractory_drop = 3.0;
  p.gamma_ref = 0.6;
  p.gamma_syn = 0.4;
  for (const double ext : {0.35, 0.5, 0.8, 1.2, 2.0}) {
    int bound = 1;
    while (-p.refractory_drop * std::pow(p.gamma_ref, bound - 1) + ext + p.gamma_syn <=
           std::atanh(p.threshold))
      ++bound;
    PfNeuronPool pool(p);
    int last = -1000;
    int count = 0;
    for (int k = 1; k <= 400; ++k) {
      pool.update(k * kCycle, {ext, ext});
      if (!pool.neuron(0).spike) continue;
      if (last > 0) {
        EXPECT_GE(k - last, bound) << "ext " << ext;
      }
      last = k;
      ++count;
    }
    EXPECT_GT(count, 10) << "ext " << ext;
    EXPECT_GE(bound, 2) << "ext " << ext;  // the refractoriness does forbid back-to-back spikes
  }
  // Without refractoriness (R = 0) and a supra-threshold input the neuron fires every cycle.
  p.refractory_drop = 0.0;
  PfNeuronPool free_pool(p);
  for (int k = 1; k <= 50; ++k) {
    free_pool.update(k * kCycle, {0.5, 0.5});
    EXPECT_TRUE(free_pool.neuron(0).spike);
  }
}

TEST(PfNeuronPool, SilentBelowThreshold) {
  PatternFormationParams p;  // Theta 0.2: tanh(x) < 0.2 for x < 0.2027
  PfNeuronPool pool(p);
  for (int k = 1; k <= 100; ++k) {
    pool.update(k * kCycle, {-0.5, 0.1});
    EXPECT_FALSE(pool.neuron(0).spike);
    EXPECT_FALSE(pool.neuron(1).spike);
  }
}

TEST(PfNeuronPool, InterNeuronWeightAndOwnPspSelfTerm) {
  PatternFormationParams p;
  p.gamma_syn = 0.0;
  p.weights[0][1] = 1.0;  // neuron 1's PSP excites neuron 0
  PfNeuronPool pool(p);
  pool.update(kCycle, {0.1, 0.5});  // neuron 0 sub-threshold (tanh 0.1 < 0.2), neuron 1 fires
  EXPECT_FALSE(pool.neuron(0).spike);
  EXPECT_TRUE(pool.neuron(1).spike);
  pool.update(2 * kCycle, {0.1, 0.5});
  // h_syn_0 = w01 exp(-0.005 / tau_psp); h_0 = tanh(h_syn_0 + 0.1) = 0.706 >= 0.2.
  const double psp = std::exp(-kCycle / p.tau_psp);
  EXPECT_NEAR(pool.neuron(0).h_syn, psp, 1e-12);
  EXPECT_TRUE(pool.neuron(0).spike);

  PatternFormationParams q;
  q.self_term = PfSynapticSelfTerm::own_psp;
  q.gamma_syn = 0.5;
  PfNeuronPool own(q);
  own.update(kCycle, {0.5, 0.5});  // fires at 5 ms
  own.update(2 * kCycle, {0.5, 0.5});
  EXPECT_NEAR(own.neuron(0).h_syn, 0.5 * psp, 1e-12);
}

}  // namespace
}  // namespace felis::neural
