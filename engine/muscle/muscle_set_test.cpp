// The 20-muscle set: layout, initialisation without transients and torque assembly, on the
// made-up set of test_muscle_set.hpp. (The cat's own numbers, and the standing strength check of
// docs/model.md (Muscles), are tested where they are written: scenarios/muscle_loader_test.cpp.)
#include "engine/muscle/muscle_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/muscle/test_muscle_set.hpp"

namespace felis::muscle {
namespace {

using testing::kArm;
using testing::kBfpKneeArm;
using testing::test_muscle_set;
using testing::test_reference_posture;

TEST(Layout, LegsAndMuscleIndices) {
  EXPECT_EQ(first_muscle(0), 0);
  EXPECT_EQ(first_muscle(1), 6);
  EXPECT_EQ(first_muscle(2), 12);
  EXPECT_EQ(first_muscle(3), 16);
  EXPECT_EQ(muscle_full_name(0), "LF_SF");
  EXPECT_EQ(muscle_full_name(9), "RF_EE");
  EXPECT_EQ(muscle_full_name(12), "LH_IP");
  EXPECT_EQ(muscle_full_name(18), "RH_BFP");
  EXPECT_EQ(muscle_full_name(19), "RH_VA");
  for (int i = 0; i < kNumMuscles; ++i) {
    const int leg = leg_of_muscle(i);
    EXPECT_GE(i - first_muscle(leg), 0);
    EXPECT_LT(i - first_muscle(leg), muscles_in_leg(leg));
  }
}

TEST(Spec, TestSetHasTheNamedMusclesInOrder) {
  const MuscleSetSpec spec = test_muscle_set();
  ASSERT_EQ(spec.muscles.size(), 20u);
  for (int i = 0; i < kNumMuscles; ++i) {
    EXPECT_EQ(spec.muscles[i].name, muscle_short_name(i));
    EXPECT_EQ(spec.muscles[i].leg, leg_of_muscle(i));
  }
}

TEST(Spec, WrongSizeOrLegThrows) {
  MuscleSetSpec spec = test_muscle_set();
  spec.muscles.pop_back();
  EXPECT_THROW(MuscleSet{spec}, std::invalid_argument);
  spec = test_muscle_set();
  spec.muscles[0].leg = 3;
  EXPECT_THROW(MuscleSet{spec}, std::invalid_argument);
}

TEST(MuscleSet, ReferencePostureGivesReferenceLengths) {
  MuscleSet set(test_muscle_set());
  const auto q = test_reference_posture();
  set.init(q.data(), 0.2);
  for (int i = 0; i < kNumMuscles; ++i) {
    const MuscleParams& p = set.spec().muscles[i].params;
    EXPECT_NEAR(set.l_mtu(i), p.l_slack + p.l_opt, 1e-12) << muscle_full_name(i);
    EXPECT_NEAR(set.act(i), 0.2, 1e-15);
  }
}

TEST(MuscleSet, InitialisedAtEquilibriumHasNoForceTransient) {
  MuscleSet set(test_muscle_set());
  const auto q = test_reference_posture();
  double stim[kNumMuscles];
  for (int i = 0; i < kNumMuscles; ++i) stim[i] = 0.05 + 0.04 * i;
  set.init(q.data(), stim);
  double f0[kNumMuscles];
  for (int i = 0; i < kNumMuscles; ++i) {
    f0[i] = set.force(i);
    EXPECT_GT(f0[i], 0.0);
  }
  for (int k = 0; k < 200; ++k) {
    double tau[kNumJoints] = {};
    set.step(0.001, stim, q.data(), tau);
  }
  for (int i = 0; i < kNumMuscles; ++i) {
    EXPECT_NEAR(set.force(i), f0[i], 1e-6 * set.spec().muscles[i].params.f_max)
        << muscle_full_name(i);
    EXPECT_FALSE(set.clamped(i));
  }
}

TEST(MuscleSet, TorquesAreSignedArmTimesForceSummedPerJoint) {
  MuscleSet set(test_muscle_set());
  const auto q = test_reference_posture();
  double stim[kNumMuscles];
  for (int i = 0; i < kNumMuscles; ++i) stim[i] = 0.1 + 0.03 * i;
  set.init(q.data(), stim);
  double tau[kNumJoints];
  for (int j = 0; j < kNumJoints; ++j) tau[j] = 100.0 + j;  // step() adds into this
  set.step(0.001, stim, q.data(), tau);
  // Hand assembly from the sign table (docs/model.md, Muscles) with the test set's arms:
  auto F = [&](int leg, int k) { return set.force(muscle_index(leg, k)); };
  for (int leg : {2, 3}) {  // hindlimbs: IP -hip, BFA +hip, BFP +hip +knee, VA -knee
    EXPECT_NEAR(tau[3 * leg + 0] - (100.0 + 3 * leg), kArm * (-F(leg, 0) + F(leg, 1) + F(leg, 2)),
                1e-12);
    EXPECT_NEAR(tau[3 * leg + 1] - (101.0 + 3 * leg), kBfpKneeArm * F(leg, 2) - kArm * F(leg, 3),
                1e-12);
    EXPECT_NEAR(tau[3 * leg + 2], 102.0 + 3 * leg, 1e-12);  // no ankle muscle
  }
  for (int leg : {0, 1}) {  // forelimbs: SF -, SE +, EF -, EE +, WF +, WE -
    EXPECT_NEAR(tau[3 * leg + 0] - (100.0 + 3 * leg), kArm * (-F(leg, 0) + F(leg, 1)), 1e-12);
    EXPECT_NEAR(tau[3 * leg + 1] - (101.0 + 3 * leg), kArm * (-F(leg, 2) + F(leg, 3)), 1e-12);
    EXPECT_NEAR(tau[3 * leg + 2] - (102.0 + 3 * leg), kArm * (F(leg, 4) - F(leg, 5)), 1e-12);
  }
}

TEST(MuscleSet, ActivationRisesAndDecaysExponentially) {
  MuscleSetSpec spec = test_muscle_set();
  for (MuscleSpec& m : spec.muscles) m.params.tau_deact = 0.04;
  MuscleSet set(spec);
  const auto q = test_reference_posture();
  set.init(q.data(), 0.01);
  double stim[kNumMuscles];
  for (double& s : stim) s = 1.0;
  double tau[kNumJoints] = {};
  for (int k = 0; k < 20; ++k) set.step(0.001, stim, q.data(), tau);
  const double a20 = 1.0 - 0.99 * std::exp(-0.02 / 0.01);  // rise, tau_act = 10 ms
  for (int i = 0; i < kNumMuscles; ++i) EXPECT_NEAR(set.act(i), a20, 1e-12);
  for (double& s : stim) s = 0.0;  // clipped to 0.01
  for (int k = 0; k < 40; ++k) set.step(0.001, stim, q.data(), tau);
  const double a60 = 0.01 + (a20 - 0.01) * std::exp(-0.04 / 0.04);  // decay, tau_deact = 40 ms
  for (int i = 0; i < kNumMuscles; ++i) EXPECT_NEAR(set.act(i), a60, 1e-12);
}

TEST(MuscleSet, AccessorsAreConsistent) {
  MuscleSet set(test_muscle_set());
  const auto q = test_reference_posture();
  set.init(q.data(), 0.3);
  for (int i = 0; i < kNumMuscles; ++i) {
    const MuscleParams& p = set.spec().muscles[i].params;
    EXPECT_NEAR(set.l_ce_norm(i) * p.l_opt, set.l_ce(i), 1e-15);
    // l_MTU = l_slack + l_opt and f_l ~ 1 near the optimum: the tendon takes the strain
    // eps = eps_ref sqrt(A), so l_CE / l_opt ~ 1 - (l_slack / l_opt) eps_ref sqrt(A).
    EXPECT_NEAR(set.l_ce_norm(i), 1.0 - p.l_slack / p.l_opt * 0.04 * std::sqrt(0.3), 0.005);
  }
}

}  // namespace
}  // namespace felis::muscle
