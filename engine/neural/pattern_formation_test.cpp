#include "engine/neural/pattern_formation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "engine/neural/gait_presets.hpp"
#include "engine/neural/rhythm_generator.hpp"

namespace felis::neural {
namespace {

constexpr double kCycle = 0.005;

// A neuron that fires on every cycle of a supra-threshold input (no refractoriness, no self
// term), so that pf after the k-th burst cycle is exactly pf_full_scale * k / B.
PatternFormationParams every_cycle_firing(int burst_cycles) {
  PatternFormationParams p;
  p.refractory_drop = 0.0;
  p.gamma_syn = 0.0;
  p.first_burst_spike_count = burst_cycles;
  return p;
}

// Square-wave RG output: +0.5 for B cycles (the flexor burst), then -0.5 for B cycles.
double square_rg(long cycle, int burst_cycles) {
  return (cycle % (2 * burst_cycles)) < burst_cycles ? 0.5 : -0.5;
}

TEST(PatternFormation, BurstWindowFollowsEq1ForSeveralPhiPsi) {
  const int B = 100;
  // (phi, psi): Table I hindlimb optimum, forelimb PF_2 optimum, both ends of Table I's ranges.
  const std::vector<std::pair<double, double>> cases{
      {0.034, 13.234}, {0.230, 29.756}, {0.0143, 32.120}, {-2.0, 5.0}, {10.0, 45.0}, {5.0, 20.0}};
  for (const auto& [phi, psi] : cases) {
    PatternFormationParams p = every_cycle_firing(B);
    p.hindlimb.phi = {phi, phi};
    p.hindlimb.psi = {psi, psi};
    PatternFormation pf(p);
    // Expected by hand: Y >= 0.5 on burst cycle k (1..B) iff 2k/B in [mu(1-w), mu(1+w)].
    const double mu = (30.0 - phi) / 30.0;
    const double w = psi / 50.0;
    std::set<int> expected;
    std::set<int> ambiguous;  // within rounding of a window edge
    for (int k = 1; k <= B; ++k) {
      const double x = 2.0 * k / B;
      if (std::fabs(x - mu * (1.0 - w)) < 1e-9 || std::fabs(x - mu * (1.0 + w)) < 1e-9)
        ambiguous.insert(k);
      else if (x >= mu * (1.0 - w) && x <= mu * (1.0 + w))
        expected.insert(k);
    }
    std::set<int> measured;
    for (long c = 0; c < 6L * B; ++c) {
      const double rg = square_rg(c, B);
      pf.step(kCycle, {rg, rg, rg, rg});
      const int burst = static_cast<int>(c / (2 * B));
      const int k = static_cast<int>(c % (2 * B)) + 1;  // 1..B in the burst, > B after it
      if (k > B) {
        EXPECT_EQ(pf.Y(kLegLH, 0), 0.0);  // gated outside the burst
        continue;
      }
      if (burst == 2 && pf.Y(kLegLH, 0) >= 0.5 && !ambiguous.count(k)) measured.insert(k);
      EXPECT_EQ(pf.spike(kLegLH, 0), 1.0);
    }
    EXPECT_EQ(measured, expected) << "phi " << phi << " psi " << psi;
    // Onset and duration as fractions of the burst: mu(1-w)/2 and about mu w (w when mu = 1).
    if (!expected.empty()) {
      EXPECT_NEAR((*expected.begin() - 1.0) / B, std::max(0.0, mu * (1.0 - w) / 2.0), 1.0 / B);
      const double upper = std::min(1.0, mu * (1.0 + w) / 2.0);
      const double lower = std::max(0.0, mu * (1.0 - w) / 2.0);
      EXPECT_NEAR(static_cast<double>(expected.size()) / B, upper - lower, 1.5 / B);
    }
  }
}

TEST(PatternFormation, PreviousBurstNormalisationAndFixedIncrement) {
  const int B = 40;
  PatternFormationParams p = every_cycle_firing(B);
  p.first_burst_spike_count = 10.0;  // deliberately wrong for the first burst only
  PatternFormation pf(p);
  std::vector<double> end_of_burst_pf;
  for (long c = 0; c < 8L * B; ++c) {
    const double rg = square_rg(c, B);
    pf.step(kCycle, {rg, rg, rg, rg});
    if (c % (2 * B) == B - 1) end_of_burst_pf.push_back(pf.pf(kLegRF, 1));
  }
  ASSERT_EQ(end_of_burst_pf.size(), 4u);
  EXPECT_NEAR(end_of_burst_pf[0], 2.0 * B / 10.0, 1e-9);  // 40 spikes of 2/10
  for (std::size_t n = 1; n < 4; ++n) EXPECT_NEAR(end_of_burst_pf[n], 2.0, 1e-9);  // 40 of 2/40
  EXPECT_EQ(pf.burst_spike_count(kLegRF, 1), B);

  p.normalisation = PfNormalisation::fixed_increment;
  p.pf_fixed_increment = 0.03;
  PatternFormation fixed(p);
  for (long c = 0; c < 3L * B; ++c) {
    const double rg = square_rg(c, B);
    fixed.step(kCycle, {rg, rg, rg, rg});
  }
  EXPECT_NEAR(fixed.pf(kLegLF, 0), 0.03 * B, 1e-9);
}

TEST(PatternFormation, DefaultNeuronsUnderWalkRhythmBurstOnlyInSwing) {
  // Paper Table I values, default spiking parameters, RG walk at dt = 1 ms.
  RhythmGenerator rg(gait_network_spec(GaitPattern::walk));
  PatternFormationParams ungated_params;
  ungated_params.gate_outside_burst = false;
  PatternFormation pf(PatternFormationParams{});
  PatternFormation ungated(ungated_params);
  std::array<std::array<double, kPfNeuronsPerLeg>, kNumLegs> burst_peak{};
  std::array<std::array<double, kPfNeuronsPerLeg>, kNumLegs> worst_peak{};
  for (auto& row : worst_peak) row.fill(1.0);
  double stance_max_ungated = 0.0;
  std::array<bool, kNumLegs> previous_burst{};
  std::array<int, kNumLegs> bursts_seen{};
  for (int k = 0; k < 12000; ++k) {
    rg.step(0.001);
    pf.step(0.001, rg.outputs());
    ungated.step(0.001, rg.outputs());
    if (rg.time() < 3.0) continue;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
        if (!pf.in_burst(leg)) {
          EXPECT_EQ(pf.Y(leg, i), 0.0);
          const bool narrow = !is_hindlimb(leg) && i == 0;  // psi_1^F = 1.32, see docs
          if (!narrow) stance_max_ungated = std::max(stance_max_ungated, ungated.Y(leg, i));
        }
        burst_peak[leg][i] = std::max(burst_peak[leg][i], pf.Y(leg, i));
      }
      // At the end of each of the leg's bursts record its peaks (skip the first, partly seen).
      if (previous_burst[leg] && !pf.in_burst(leg)) {
        if (++bursts_seen[leg] > 1)
          for (int i = 0; i < kPfNeuronsPerLeg; ++i)
            worst_peak[leg][i] = std::min(worst_peak[leg][i], burst_peak[leg][i]);
        burst_peak[leg].fill(0.0);
      }
      previous_burst[leg] = pf.in_burst(leg);
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_GE(bursts_seen[leg], 10);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (is_hindlimb(leg)) {
      EXPECT_GT(worst_peak[leg][0], 0.9) << kLegNames[leg];
      EXPECT_GT(worst_peak[leg][1], 0.9) << kLegNames[leg];
    } else {
      EXPECT_GT(worst_peak[leg][1], 0.9) << kLegNames[leg];
    }
  }
  // Even without the gate, eq 1 stays small in stance for all but the narrow forelimb PF_1:
  // pf holds near 2 there; with one spike fewer than the previous burst (pf = 2 * 26/27) the
  // forelimb PF_2 (mu 0.9995, w 0.642) gives exp(log 0.5 * (0.926 / 0.642)^3) = 0.125.
  EXPECT_LT(stance_max_ungated, 0.15);
}

TEST(PatternFormation, AnyStepSizeGivesTheSameNeuralCycles) {
  // RG output held per 5 ms cycle; stepping at 1 ms and at 5 ms must give identical outputs.
  const auto rg_at = [](long cycle) {
    const double s = std::sin(2.0 * 3.14159265358979323846 * cycle * kCycle / 0.8);
    return std::array<double, kNumLegs>{s, -s, 0.7 * s, 0.4 - s};
  };
  PatternFormation fine(PatternFormationParams{});
  PatternFormation coarse(PatternFormationParams{});
  for (long c = 0; c < 600; ++c) {
    for (int sub = 0; sub < 5; ++sub) fine.step(0.001, rg_at(c));
    coarse.step(kCycle, rg_at(c));
    ASSERT_EQ(fine.cycles(), c + 1);
    ASSERT_EQ(coarse.cycles(), c + 1);
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (int i = 0; i < kPfNeuronsPerLeg; ++i) {
        EXPECT_EQ(fine.Y(leg, i), coarse.Y(leg, i));
        EXPECT_EQ(fine.spike(leg, i), coarse.spike(leg, i));
      }
  }
  // A 12 ms step runs two cycles and carries 2 ms over.
  PatternFormation odd(PatternFormationParams{});
  odd.step(0.012, rg_at(0));
  EXPECT_EQ(odd.cycles(), 2);
  odd.step(0.003, rg_at(0));
  EXPECT_EQ(odd.cycles(), 3);
}

TEST(PatternFormation, DeterministicTwinsAndReset) {
  RhythmGenerator rg(gait_network_spec(GaitPattern::trot));
  PatternFormation a(PatternFormationParams{});
  PatternFormation b(PatternFormationParams{});
  std::vector<double> first;
  std::vector<double> twin;
  std::vector<std::array<double, kNumLegs>> inputs;
  for (int k = 0; k < 4000; ++k) {
    rg.step(0.001);
    inputs.push_back(rg.outputs());
    a.step(0.001, inputs.back());
    b.step(0.001, inputs.back());
    for (int leg = 0; leg < kNumLegs; ++leg) {
      first.push_back(a.Y(leg, 0) + 10.0 * a.Y(leg, 1) + 100.0 * a.pf(leg, 0));
      twin.push_back(b.Y(leg, 0) + 10.0 * b.Y(leg, 1) + 100.0 * b.pf(leg, 0));
    }
  }
  EXPECT_EQ(first, twin);
  a.reset();
  std::vector<double> again;
  for (const auto& in : inputs) {
    a.step(0.001, in);
    for (int leg = 0; leg < kNumLegs; ++leg)
      again.push_back(a.Y(leg, 0) + 10.0 * a.Y(leg, 1) + 100.0 * a.pf(leg, 0));
  }
  EXPECT_EQ(first, again);
}

}  // namespace
}  // namespace felis::neural
