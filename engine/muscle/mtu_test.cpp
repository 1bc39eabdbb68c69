// MTU dynamics: activation, static equilibria solved independently, stability and robustness.
#include "engine/muscle/mtu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace felis::muscle {
namespace {

// The bench muscle of the brief: F_max 100 N, l_opt 0.1 m, l_slack 0.2 m, v_max 12 l_opt/s.
MuscleParams bench_muscle() {
  MuscleParams p;
  p.f_max = 100.0;
  p.l_opt = 0.1;
  p.l_slack = 0.2;
  p.v_max = 12.0;
  return p;
}

// A cat-sized muscle with a short, compliant-relative tendon (stiffer numerics).
MuscleParams cat_sized_muscle() {
  MuscleParams p;
  p.f_max = 60.0;
  p.l_opt = 0.02;
  p.l_slack = 0.02;
  p.v_max = 12.0;
  return p;
}

// Independent isometric equilibrium: bisection written here on the curve functions, solving
// f_se(eps(l)) + f_be(l) = A f_l(l) + f_pe(l) for l in (0.1, 3), returned as force / F_max.
double independent_isometric_force(const MuscleParams& p, double l_mtu, double act) {
  const CurveParams& c = p.curves;
  auto g = [&](double l) {
    const double eps = (l_mtu - l * p.l_opt - p.l_slack) / p.l_slack;
    return tendon_force(eps, c) + buffer_force(l, c) -
           (act * force_length(l, c) + parallel_force(l, c));
  };
  double a = 0.1, b = 3.0;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    (g(m) > 0.0 ? a : b) = m;
  }
  const double l = 0.5 * (a + b);
  return tendon_force((l_mtu - l * p.l_opt - p.l_slack) / p.l_slack, c);
}

TEST(Activation, RisesAsOneMinusExponential) {
  const MuscleParams p = bench_muscle();
  MuscleState s = equilibrium_state(p, 0.3, 0.01);
  ASSERT_DOUBLE_EQ(s.act, 0.01);
  const double dt = 0.001;
  for (int k = 1; k <= 50; ++k) {
    step_mtu(p, dt, 1.0, 0.3, s);
    const double t = k * dt;
    // A(t) = S - (S - A0) exp(-t / tau) with S = 1, A0 = 0.01, tau = 0.01 s.
    EXPECT_NEAR(s.act, 1.0 - 0.99 * std::exp(-t / 0.01), 1e-12) << "t = " << t;
  }
}

TEST(Activation, DecaysWithItsOwnTimeConstant) {
  MuscleParams p = bench_muscle();
  p.tau_deact = 0.04;
  MuscleState s = equilibrium_state(p, 0.3, 1.0);
  for (int k = 1; k <= 40; ++k) step_mtu(p, 0.001, 0.0, 0.3, s);
  // S = 0 is clipped to 0.01: A(0.04) = 0.01 + 0.99 exp(-1).
  EXPECT_NEAR(s.act, 0.01 + 0.99 * std::exp(-1.0), 1e-12);
}

TEST(Activation, StimulationIsClippedToMinAndOne) {
  const MuscleParams p = bench_muscle();
  EXPECT_DOUBLE_EQ(clip_stimulation(-3.0, p), 0.01);
  EXPECT_DOUBLE_EQ(clip_stimulation(7.0, p), 1.0);
  EXPECT_DOUBLE_EQ(clip_stimulation(0.4, p), 0.4);
  EXPECT_DOUBLE_EQ(clip_stimulation(std::nan(""), p), 0.01);
}

TEST(Equilibrium, BenchCaseRestsAtOptimalLengthWithFmax) {
  // l_MTU = 0.308 = l_opt + l_slack (1 + eps_ref): with l_CE = l_opt, f_l = 1, f_pe = 0 and
  // f_se(0.04) = 1 = A f_l for A = 1, so v = 0 there.
  const MuscleParams p = bench_muscle();
  EXPECT_NEAR(equilibrium_fibre_length(p, 0.308, 1.0), 0.1, 1e-9);
  const MuscleState s = equilibrium_state(p, 0.308, 1.0);
  EXPECT_NEAR(s.force, 100.0, 1e-6);
  EXPECT_FALSE(s.clamped);
}

TEST(Equilibrium, SteppingSettlesOnIndependentEquilibrium) {
  for (const MuscleParams& p : {bench_muscle(), cat_sized_muscle()}) {
    const double l_ref = p.l_opt + p.l_slack;
    for (double stretch : {-0.3, -0.1, 0.0, 0.05, 0.2, 0.5}) {
      for (double stim : {0.05, 0.3, 0.7, 1.0}) {
        const double l_mtu = l_ref + stretch * p.l_opt;
        MuscleState s = equilibrium_state(p, l_mtu, 0.01);
        for (int k = 0; k < 1000; ++k) step_mtu(p, 0.001, stim, l_mtu, s);
        const double expected = independent_isometric_force(p, l_mtu, stim) * p.f_max;
        EXPECT_NEAR(s.force, expected, 0.015 * std::max(expected, 0.01 * p.f_max))
            << "stretch " << stretch << " stim " << stim;
        EXPECT_NEAR(std::fabs(s.v_ce), 0.0, 1e-6);
      }
    }
  }
}

TEST(Velocity, LengtheningMtuStretchesTheFibrePositiveVelocity) {
  // Sign trap: v_max is positive, v_CE > 0 means lengthening.
  const MuscleParams p = bench_muscle();
  MuscleState s = equilibrium_state(p, 0.3, 0.5);
  double l_mtu = 0.3;
  for (int k = 0; k < 100; ++k) {
    l_mtu += 0.05 * 0.001;  // 5 cm/s lengthening
    step_mtu(p, 0.001, 0.5, l_mtu, s);
  }
  EXPECT_GT(s.v_ce, 0.0);
  EXPECT_GT(s.force, equilibrium_state(p, 0.3, 0.5).force);  // eccentric force enhancement
  for (int k = 0; k < 100; ++k) {
    l_mtu -= 0.05 * 0.001;
    step_mtu(p, 0.001, 0.5, l_mtu, s);
  }
  EXPECT_LT(s.v_ce, 0.0);
}

TEST(Velocity, ForceBalanceHoldsAfterEveryStep) {
  // Backward Euler: the stored v_CE satisfies f_v(v) = (f_se + f_be) / (A f_l + f_pe) at the new
  // state, checked with the forward curve.
  const MuscleParams p = cat_sized_muscle();
  MuscleState s = equilibrium_state(p, 0.04, 0.01);
  for (int k = 0; k < 300; ++k) {
    const double l_mtu = 0.04 + 0.004 * std::sin(2 * 3.14159265358979 * 3.0 * k * 0.001);
    const double stim = (k / 50) % 2 ? 0.8 : 0.05;
    step_mtu(p, 0.001, stim, l_mtu, s);
    const MtuBalance b = force_balance(p, s.act, s.l_ce, l_mtu);
    const double v = s.v_ce / (p.v_max * p.l_opt);
    if (v > -1.0 && v < p.curves.lengthening_velocity_cap) {
      EXPECT_NEAR(force_velocity(v, p.curves), b.f_v, 1e-5 * (1.0 + b.f_v)) << "k = " << k;
    }
  }
}

// Step response of the force to a stimulation step, integrated with a given dt.
std::vector<double> force_response(MuscleParams p, double dt, double t_end, double stim,
                                   double l_mtu, double act0) {
  MuscleState s = equilibrium_state(p, l_mtu, act0);
  std::vector<double> out;
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k < n; ++k) {
    step_mtu(p, dt, stim, l_mtu, s);
    out.push_back(s.force);
  }
  return out;
}

TEST(Integration, ImplicitAtOneMillisecondTracksFineExplicitReference) {
  // Independent integrator: forward Euler with 10 us steps as the reference trajectory.
  MuscleParams fine = bench_muscle();
  fine.numerics.integrator = MtuIntegrator::explicit_euler;
  fine.numerics.explicit_max_substep = 1e-5;
  const std::vector<double> ref = force_response(fine, 0.001, 0.2, 1.0, 0.3, 0.01);
  const std::vector<double> coarse = force_response(bench_muscle(), 0.001, 0.2, 1.0, 0.3, 0.01);
  ASSERT_EQ(ref.size(), coarse.size());
  for (size_t k = 0; k < ref.size(); ++k) {
    EXPECT_NEAR(coarse[k], ref[k], 0.015 * 100.0) << "k = " << k;
  }
  EXPECT_NEAR(coarse.back(), ref.back(), 0.001 * 100.0);
}

TEST(Integration, NoOscillationAtMinimalActivationForHalfAndOneMillisecond) {
  // The stiffest regime: A = 0.01, short tendon. The force must settle monotonically.
  for (double dt : {0.0005, 0.001, 0.002}) {
    const MuscleParams p = cat_sized_muscle();
    const std::vector<double> f = force_response(p, dt, 0.3, 0.0, 0.042, 0.5);
    int sign_changes = 0;
    for (size_t k = 2; k < f.size(); ++k) {
      const double d1 = f[k] - f[k - 1], d0 = f[k - 1] - f[k - 2];
      if (d1 * d0 < 0.0 && std::fabs(d1) > 1e-9 * p.f_max) ++sign_changes;
    }
    EXPECT_LE(sign_changes, 1) << "dt = " << dt;
    const double expected = independent_isometric_force(p, 0.042, 0.01) * p.f_max;
    EXPECT_NEAR(f.back(), expected, 0.015 * std::max(expected, 0.01 * p.f_max)) << "dt = " << dt;
  }
}

TEST(Robustness, NoNanNoNonPositiveFibreUnderExtremeInputs) {
  for (const MuscleParams& base : {bench_muscle(), cat_sized_muscle()}) {
    for (MtuIntegrator integrator :
         {MtuIntegrator::implicit_euler, MtuIntegrator::explicit_euler}) {
      MuscleParams p = base;
      p.numerics.integrator = integrator;
      for (double dt : {0.0005, 0.001, 0.002}) {
        const double l_ref = p.l_opt + p.l_slack;
        MuscleState s = equilibrium_state(p, l_ref, 0.01);
        for (int k = 0; k < 4000; ++k) {
          const int phase = (k / 250) % 8;
          double l_mtu = l_ref;
          switch (phase) {
            case 0:
              l_mtu = l_ref * (1.0 + 0.9 * std::sin(k * 0.9));
              break;  // ~100 m/s jumps
            case 1:
              l_mtu = 0.0;
              break;  // far too short
            case 2:
              l_mtu = 10.0 * l_ref;
              break;  // far too long
            case 3:
              l_mtu = -1.0;
              break;  // nonsense
            case 4:
              l_mtu = l_ref + ((k % 2) ? 0.5 : -0.5) * l_ref;
              break;  // chatter
            case 5:
              l_mtu = l_ref * 1.3;
              break;
            case 6:
              l_mtu = l_ref + 1000.0 * dt * (k % 250);
              break;  // 1000 m/s ramp
            default:
              l_mtu = l_ref;
              break;
          }
          const double stim = (k % 3 == 0) ? 0.0 : ((k % 3 == 1) ? 1.0 : 5.0);
          step_mtu(p, dt, stim, l_mtu, s);
          ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.l_ce) && std::isfinite(s.v_ce) &&
                      std::isfinite(s.act))
              << "k = " << k << " dt = " << dt;
          ASSERT_GT(s.l_ce, 0.0);
          ASSERT_GE(s.l_ce, p.numerics.l_ce_min * p.l_opt - 1e-15);
          ASSERT_LE(s.l_ce, p.numerics.l_ce_max * p.l_opt + 1e-15);
          ASSERT_GE(s.force, 0.0);
          ASSERT_GE(s.act, 0.01 - 1e-15);
          ASSERT_LE(s.act, 1.0 + 1e-15);
        }
      }
    }
  }
}

TEST(Robustness, NonFiniteInputsAreFlaggedNotPropagated) {
  const MuscleParams p = bench_muscle();
  MuscleState s = equilibrium_state(p, 0.3, 0.2);
  step_mtu(p, 0.001, std::nan(""), std::nan(""), s);
  EXPECT_TRUE(s.clamped);
  EXPECT_TRUE(std::isfinite(s.force));
  MuscleState fresh;  // l_ce = 0: never initialised
  step_mtu(p, 0.001, 0.5, 0.3, fresh);
  EXPECT_TRUE(fresh.clamped);
  EXPECT_GT(fresh.l_ce, 0.0);
  EXPECT_TRUE(std::isfinite(fresh.force));
}

TEST(Robustness, FarTooShortMtuClampsAndFlags) {
  const MuscleParams p = bench_muscle();
  bool clamped = false;
  // l_MTU = 0: tendon slack, the buffer holds the fibre near 1 - w ... but cannot go below 0.1.
  const double l_ce = equilibrium_fibre_length(p, 0.0, 1.0, &clamped);
  EXPECT_GT(l_ce, 0.0);
  const double l_far = equilibrium_fibre_length(p, 100.0, 0.01, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(l_far, p.numerics.l_ce_max * p.l_opt, 1e-12);
}

// The muscle set's path (constants and activation decay computed once, then step_mtu with them)
// must give exactly the numbers of the plain step_mtu, which computes both itself every step.
// Muscles differ in size, integrator, time constants and iteration limit; the MTU lengths move so
// that some shorten, some lengthen and some go slack.
TEST(StepMtu, PrecomputedConstantsGiveTheSameNumbers) {
  std::vector<MuscleParams> params{bench_muscle(), cat_sized_muscle(), bench_muscle(),
                                   cat_sized_muscle(), bench_muscle()};
  params[2].numerics.integrator = MtuIntegrator::explicit_euler;
  params[3].tau_deact = 0.04;
  params[4].numerics.max_newton_iterations = 2;  // some solves stop at the iteration limit
  const int n = static_cast<int>(params.size());
  for (double dt : {0.001, 0.002, 0.0}) {  // one substep, two substeps, no step at all
    std::vector<MuscleState> plain(n), cached(n);
    std::vector<double> rest(n);
    for (int i = 0; i < n; ++i) {
      rest[i] = params[i].l_slack + params[i].l_opt;
      plain[i] = cached[i] = equilibrium_state(params[i], rest[i], 0.05);
    }
    for (int step = 0; step < 300; ++step) {
      for (int i = 0; i < n; ++i) {
        const MuscleParams& p = params[i];
        const double stim = 0.5 + 0.5 * std::sin(0.05 * step + i);
        const double l_mtu = rest[i] * (1.0 + 0.08 * std::sin(0.03 * step * (i + 1)));
        const double tau = clip_stimulation(stim, p) > cached[i].act ? p.tau_act : p.tau_deact;
        step_mtu(p, mtu_constants(p), dt, stim, l_mtu, std::exp(-dt / tau), cached[i]);
        step_mtu(p, dt, stim, l_mtu, plain[i]);
        ASSERT_EQ(cached[i].act, plain[i].act) << "muscle " << i << " step " << step;
        ASSERT_EQ(cached[i].l_ce, plain[i].l_ce) << "muscle " << i << " step " << step;
        ASSERT_EQ(cached[i].v_ce, plain[i].v_ce);
        ASSERT_EQ(cached[i].force, plain[i].force);
        ASSERT_EQ(cached[i].stim, plain[i].stim);
        ASSERT_EQ(cached[i].l_mtu, plain[i].l_mtu);
        ASSERT_EQ(cached[i].v_se, plain[i].v_se);
        ASSERT_EQ(cached[i].clamped, plain[i].clamped);
      }
    }
    if (dt > 0.0) {
      EXPECT_GT(plain[0].force, 0.0);  // the run did load the muscles
    } else {
      EXPECT_EQ(plain[0].l_mtu, rest[0]);  // dt = 0 leaves every state as it was
    }
  }
}

}  // namespace
}  // namespace felis::muscle
