#include "engine/neural/rhythm_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/neural/phase_analysis.hpp"

namespace felis::neural {
namespace {

struct Trace {
  std::vector<double> t;
  std::array<std::vector<double>, kNumLegs> y;
};

// Runs the network for `duration` s with step dt and optional foot-contact schedule.
template <typename Contact>
Trace run(RhythmGenerator& rg, double dt, double duration, Contact contact) {
  Trace tr;
  const auto steps = static_cast<long>(std::lround(duration / dt));
  for (long k = 0; k < steps; ++k) {
    rg.step(dt, contact(rg.time()));
    tr.t.push_back(rg.time());
    for (int leg = 0; leg < kNumLegs; ++leg) tr.y[leg].push_back(rg.output(leg));
  }
  return tr;
}

Trace run_free(RhythmGenerator& rg, double dt, double duration) {
  return run(rg, dt, duration, [](double) { return std::array<double, kNumLegs>{}; });
}

double settled_period(const Trace& tr, int leg, double t_start) {
  return mean_period(upward_crossing_times(tr.t, tr.y[leg]), t_start);
}

double peak_to_peak(const Trace& tr, int leg, double t_start) {
  double lo = 1e9;
  double hi = -1e9;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] < t_start) continue;
    lo = std::min(lo, tr.y[leg][k]);
    hi = std::max(hi, tr.y[leg][k]);
  }
  return hi - lo;
}

TEST(RhythmGenerator, OscillatesOnlyInsideTheMatsuokaBand) {
  // Band (1 + tau/T, 1 + b) = (1.0833, 3.5). Below it the pair settles to a common equilibrium,
  // above it one neuron wins for good: in both cases the output stops changing.
  for (const double a : {1.0, 1.06, 3.6, 4.0}) {
    RhythmNetworkSpec spec;
    spec.neuron.a = a;
    RhythmGenerator rg(spec);
    const Trace tr = run_free(rg, 0.001, 60.0);
    EXPECT_LT(peak_to_peak(tr, kLegLH, 40.0), 1e-3) << "a = " << a;
    EXPECT_EQ(rg.free_period(), 0.0);
  }
  for (const double a : {1.12, 2.0, 3.4}) {
    RhythmNetworkSpec spec;
    spec.neuron.a = a;
    RhythmGenerator rg(spec);
    const Trace tr = run_free(rg, 0.001, 60.0);
    EXPECT_GT(peak_to_peak(tr, kLegLH, 40.0), 0.5) << "a = " << a;
  }
}

TEST(RhythmGenerator, ReferencePeriodAndMatsuoka2011Estimate) {
  RhythmNetworkSpec spec;  // tau 0.05, T 0.6, a 2, b 2.5, c 1
  RhythmGenerator rg(spec);
  const Trace tr = run_free(rg, 0.001, 30.0);
  const double period = settled_period(tr, kLegLH, 10.0);
  EXPECT_NEAR(period, 1.126, 0.005);  // reference section 3 (simulation)
  // Matsuoka 2011 runs about 14 % short at tau/T = 1/12 ...
  const double short_fraction = (period - matsuoka2011_period(spec.neuron)) / period;
  EXPECT_GT(short_fraction, 0.10);
  EXPECT_LT(short_fraction, 0.18);
  // ... and within about 1 % at tau/T = 1/2.
  RhythmNetworkSpec half;
  half.neuron.tau = 0.3;
  RhythmGenerator rg_half(half);
  const Trace tr_half = run_free(rg_half, 0.001, 40.0);
  const double period_half = settled_period(tr_half, kLegLH, 15.0);
  EXPECT_NEAR(period_half / matsuoka2011_period(half.neuron), 1.0, 0.02);
}

TEST(RhythmGenerator, PeriodScalesWithTauAndTTogetherAndNotWithDrive) {
  RhythmNetworkSpec base;
  RhythmGenerator rg_base(base);
  const Trace tr_base = run_free(rg_base, 0.001, 40.0);
  const double p0 = settled_period(tr_base, kLegLH, 15.0);

  RhythmNetworkSpec doubled = base;  // tau and T both doubled: the same orbit at half speed
  doubled.neuron.tau *= 2.0;
  doubled.neuron.T *= 2.0;
  RhythmGenerator rg_doubled(doubled);
  const Trace tr_doubled = run_free(rg_doubled, 0.001, 80.0);
  EXPECT_NEAR(settled_period(tr_doubled, kLegLH, 30.0), 2.0 * p0, 2e-3 * p0);

  RhythmNetworkSpec faster = base;  // time_scale 2 halves the period
  faster.time_scale = 2.0;
  RhythmGenerator rg_faster(faster);
  const Trace tr_faster = run_free(rg_faster, 0.001, 20.0);
  EXPECT_NEAR(settled_period(tr_faster, kLegLH, 8.0), 0.5 * p0, 2e-3 * p0);

  RhythmNetworkSpec tau_only = base;  // tau alone does change the period
  tau_only.neuron.tau *= 2.0;
  RhythmGenerator rg_tau(tau_only);
  const Trace tr_tau = run_free(rg_tau, 0.001, 40.0);
  EXPECT_GT(std::fabs(settled_period(tr_tau, kLegLH, 15.0) - p0), 0.05 * p0);

  // The equations are positively homogeneous in (x, v, c): c = 2 gives the same period and
  // exactly twice the amplitude.
  RhythmNetworkSpec strong = base;
  strong.neuron.c = 2.0;
  RhythmGenerator rg_strong(strong);
  const Trace tr_strong = run_free(rg_strong, 0.001, 40.0);
  EXPECT_NEAR(settled_period(tr_strong, kLegLH, 15.0), p0, 1e-3 * p0);
  EXPECT_NEAR(peak_to_peak(tr_strong, kLegLH, 15.0), 2.0 * peak_to_peak(tr_base, kLegLH, 15.0),
              1e-3);
}

TEST(RhythmGenerator, StableAndConsistentAtOneAndFiveMilliseconds) {
  RhythmNetworkSpec spec;
  RhythmGenerator fine(spec);
  RhythmGenerator coarse(spec);
  const Trace tr_fine = run_free(fine, 0.001, 30.0);
  const Trace tr_coarse = run_free(coarse, 0.005, 30.0);
  const double p_fine = settled_period(tr_fine, kLegLH, 10.0);
  const double p_coarse = settled_period(tr_coarse, kLegLH, 10.0);
  EXPECT_NEAR(p_coarse, p_fine, 1e-3 * p_fine);
  EXPECT_NEAR(peak_to_peak(tr_coarse, kLegLH, 10.0), peak_to_peak(tr_fine, kLegLH, 10.0), 1e-3);
}

TEST(RhythmGenerator, DeterministicStartPlacesEachLegAtItsLag) {
  // Uncoupled legs started at lags phi_i cross zero upward first at phi_i * P (phi = 0 at P).
  RhythmNetworkSpec spec;
  spec.initial_phase_lag = {0.1, 0.6, 0.0, 0.35};
  RhythmGenerator rg(spec);
  const double period = rg.free_period();
  ASSERT_NEAR(period, 1.126, 0.005);
  EXPECT_NEAR(rg.output(kLegLH), 0.0, 0.02);  // LH starts at its phase origin
  const Trace tr = run_free(rg, 0.001, 3.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::vector<double> up = upward_crossing_times(tr.t, tr.y[leg]);
    ASSERT_FALSE(up.empty());
    const double lag = spec.initial_phase_lag[leg];
    const double expected = (lag > 0.0 ? lag : 1.0) * period;
    EXPECT_NEAR(up.front(), expected, 0.01 * period) << kLegNames[leg];
  }
}

TEST(RhythmGenerator, ResetAndTwinInstancesAreBitIdentical) {
  RhythmNetworkSpec spec;
  spec.same_type_coupling[kLegLF][kLegLH] = 0.3;
  spec.feedback_gain = 0.5;
  const auto contact = [](double t) {
    const double g = std::fmod(t, 0.8) < 0.5 ? 1.0 : 0.0;
    return std::array<double, kNumLegs>{g, 1.0 - g, 0.5, g};
  };
  RhythmGenerator a(spec);
  RhythmGenerator b(spec);
  const Trace ta = run(a, 0.001, 5.0, contact);
  const Trace tb = run(b, 0.001, 5.0, contact);
  a.reset();
  const Trace tc = run(a, 0.001, 5.0, contact);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_EQ(ta.y[leg], tb.y[leg]);
    EXPECT_EQ(ta.y[leg], tc.y[leg]);
  }
}

TEST(RhythmGenerator, FootContactFeedbackEntrainsTheRhythm) {
  // A stepping pattern with period P_f (loaded 60 % of it) pulls the 1.126 s oscillator to P_f.
  for (const double forced_period : {0.9, 1.3}) {
    RhythmNetworkSpec spec;
    spec.feedback_gain = 0.5;
    RhythmGenerator rg(spec);
    const auto contact = [forced_period](double t) {
      const double g = std::fmod(t, forced_period) < 0.6 * forced_period ? 1.0 : 0.0;
      return std::array<double, kNumLegs>{g, g, g, g};
    };
    const Trace tr = run(rg, 0.001, 40.0, contact);
    EXPECT_NEAR(settled_period(tr, kLegLH, 20.0), forced_period, 0.005 * forced_period);
  }
  // With the gain at 0 the same contact has no effect.
  RhythmNetworkSpec off;
  RhythmGenerator rg_off(off);
  const Trace tr_off = run(rg_off, 0.001, 30.0, [](double t) {
    const double g = std::fmod(t, 0.9) < 0.54 ? 1.0 : 0.0;
    return std::array<double, kNumLegs>{g, g, g, g};
  });
  EXPECT_NEAR(settled_period(tr_off, kLegLH, 10.0), 1.126, 0.005);
}

TEST(RhythmGenerator, OutputIsFlexorMinusExtensor) {
  RhythmGenerator rg(RhythmNetworkSpec{});
  for (int k = 0; k < 700; ++k) {
    rg.step(0.001);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const HalfCentreState& s = rg.state(leg);
      EXPECT_DOUBLE_EQ(rg.flexor(leg), std::max(0.0, s.x_flexor));
      EXPECT_DOUBLE_EQ(rg.extensor(leg), std::max(0.0, s.x_extensor));
      EXPECT_DOUBLE_EQ(rg.output(leg), rg.flexor(leg) - rg.extensor(leg));
    }
  }
}

// The free limit cycle is computed once per neuron and time scale and shared: generators built
// in any order must each get their own neuron's cycle. Scaling time by 2 halves the sampled period
// (the same orbit, every time constant halved); doubling the drive c doubles the orbit (the
// equations are positively homogeneous in x, v and c), to within one sample of the recorded cycle
// (the fixed asymmetric start does not scale with c, so the samples fall elsewhere on the orbit).
// A cycle taken from the wrong neuron would be off by the whole amplitude.
TEST(RhythmGenerator, SharedLimitCycleBelongsToItsOwnNeuron) {
  RhythmNetworkSpec base;
  base.neuron.tau = 0.047;  // a neuron no other test builds, so this one computes it first
  RhythmNetworkSpec faster = base;
  faster.time_scale = 2.0;
  RhythmNetworkSpec strong = base;
  strong.neuron.c = 2.0 * base.neuron.c;

  const RhythmGenerator first(base);
  const RhythmGenerator fast(faster);
  const RhythmGenerator driven(strong);
  const RhythmGenerator again(base);
  ASSERT_GT(first.free_period(), 0.0);
  EXPECT_EQ(again.free_period(), first.free_period());
  EXPECT_NEAR(fast.free_period(), 0.5 * first.free_period(), 1e-9 * first.free_period());
  EXPECT_NEAR(driven.free_period(), first.free_period(), 1e-9 * first.free_period());
  for (double phase : {0.0, 0.3, 0.7}) {
    const HalfCentreState a = first.free_limit_cycle_state(phase);
    const HalfCentreState b = again.free_limit_cycle_state(phase);
    const HalfCentreState d = driven.free_limit_cycle_state(phase);
    EXPECT_EQ(b.x_flexor, a.x_flexor);
    EXPECT_EQ(b.v_extensor, a.v_extensor);
    EXPECT_NEAR(d.x_flexor, 2.0 * a.x_flexor, 5e-3);
    EXPECT_NEAR(d.v_extensor, 2.0 * a.v_extensor, 5e-3);
  }
}

}  // namespace
}  // namespace felis::neural
