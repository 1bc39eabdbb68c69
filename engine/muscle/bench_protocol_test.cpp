// Bench protocols: the F_max case, sampling, and MTU-measured force-length / force-velocity curves
// compared with the closed-form curves.
#include "engine/muscle/bench_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::muscle {
namespace {

MuscleParams bench_muscle() {
  MuscleParams p;
  p.f_max = 100.0;
  p.l_opt = 0.1;
  p.l_slack = 0.2;
  p.v_max = 12.0;
  return p;
}

TEST(Bench, IsometricCaseSettlesAtFmax) {
  // l_MTU = 0.308 = l_opt + l_slack (1 + eps_ref): the only equilibrium at A = 1 has l_CE = l_opt
  // (f_l = 1, f_pe = 0) and tendon strain eps_ref (f_se = 1), so F = F_max.
  BenchProtocol protocol;
  protocol.type = BenchProtocol::isometric;
  protocol.l_mtu = 0.308;
  protocol.stimulation = 1.0;
  const auto samples = run_muscle_bench(bench_muscle(), protocol, 0.5, 0.001, 10);
  ASSERT_EQ(samples.size(), 51u);
  EXPECT_NEAR(samples.back().force, 100.0, 0.5);
  EXPECT_NEAR(samples.back().l_ce, 0.1, 1e-4);
  EXPECT_NEAR(samples.back().act, 1.0, 1e-6);
  EXPECT_NEAR(samples.front().act, 0.01, 1e-15);  // starts at A = 0.01
}

TEST(Bench, SamplingTimesAndIsokineticLength) {
  BenchProtocol protocol;
  protocol.type = BenchProtocol::isokinetic;
  protocol.l_mtu_start = 0.3;
  protocol.velocity = -0.05;
  protocol.stimulation = 0.5;
  const auto samples = run_muscle_bench(bench_muscle(), protocol, 0.2, 0.0005, 4);
  ASSERT_EQ(samples.size(), 101u);
  for (size_t k = 0; k < samples.size(); ++k) {
    EXPECT_NEAR(samples[k].t, k * 0.002, 1e-12);
    EXPECT_NEAR(samples[k].l_mtu, 0.3 - 0.05 * k * 0.002, 1e-12);
    EXPECT_NEAR(samples[k].stim, 0.5, 1e-15);
  }
  EXPECT_LT(samples.back().v_ce, 0.0);  // shortening
}

TEST(Bench, ForceLengthSweepLiesOnTheCurves) {
  const MuscleParams p = bench_muscle();
  for (double stim : {1.0, 0.5}) {
    const auto points = force_length_sweep(p, 0.22, 0.40, 19, stim);
    ASSERT_EQ(points.size(), 19u);
    for (const ForceLengthPoint& pt : points) {
      // Isometric balance: F / F_max = A f_l(l) + f_pe(l) (- f_be, zero here).
      const double expected = stim * force_length(pt.l_ce_norm, p.curves) +
                              parallel_force(pt.l_ce_norm, p.curves) -
                              buffer_force(pt.l_ce_norm, p.curves);
      EXPECT_NEAR(pt.force_norm, expected, 0.015 * std::max(expected, 0.05))
          << "l_mtu " << pt.l_mtu;
    }
  }
}

TEST(Bench, ForceVelocitySweepLiesOnTheCurve) {
  const MuscleParams p = bench_muscle();
  const double v_unit = p.v_max * p.l_opt;  // 1.2 m/s
  const auto points = force_velocity_sweep(p, -0.9 * v_unit, 0.9 * v_unit, 13, 1.0);
  ASSERT_GE(points.size(), 12u);
  for (const ForceVelocityPoint& pt : points) {
    // At l_CE = l_opt, f_l = 1 and f_pe = 0, so F / F_max = A f_v(v_CE) with A = 1.
    EXPECT_NEAR(pt.force_norm, force_velocity(pt.v_ce_norm, p.curves), 0.02) << pt.mtu_velocity;
    if (pt.mtu_velocity < 0.0) {
      EXPECT_LT(pt.v_ce_norm, 0.0);
      EXPECT_LT(pt.force_norm, 1.0);
    } else if (pt.mtu_velocity > 0.0) {
      EXPECT_GT(pt.v_ce_norm, 0.0);
      EXPECT_GT(pt.force_norm, 1.0);
      EXPECT_LT(pt.force_norm, 1.52);
    }
  }
}

TEST(Bench, SlowRampFibreVelocityApproachesMtuVelocity) {
  // A slow ramp is quasi-static: the tendon length barely changes, so v_CE ~ v_MTU.
  const MuscleParams p = bench_muscle();
  const auto points = force_velocity_sweep(p, -0.06, -0.06, 1, 1.0);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].v_ce_norm, -0.06 / 1.2, 0.01);
}

}  // namespace
}  // namespace felis::muscle
