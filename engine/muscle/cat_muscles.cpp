#include "engine/muscle/cat_muscles.hpp"

#include <cmath>

namespace felis::muscle {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Reference angles of the standing posture [deg], per joint k.
constexpr std::array<double, 3> kForelimbReferenceDeg{35.0, -40.0, -15.0};
constexpr std::array<double, 3> kHindlimbReferenceDeg{-40.0, 90.0, -70.0};

struct CatMuscleRow {
  const char* name;
  double f_max;    // N
  double l_opt;    // m
  double l_slack;  // m
  double v_max;    // l_opt/s
  double rho;      // [-]
  int num_crossings;
  std::array<int, 2> joint;
  std::array<double, 2> r;  // m
  std::array<int, 2> sign;
};

// Keep in step with configs/models/muscles.part.yaml (derivations are commented there).
constexpr std::array<CatMuscleRow, 4> kHindlimb{{
    {"IP", 60.0, 0.035, 0.045, 10.0, 1.0, 1, {0, 0}, {0.012, 0.0}, {-1, 0}},
    {"BFA", 100.0, 0.045, 0.045, 10.0, 1.0, 1, {0, 0}, {0.015, 0.0}, {+1, 0}},
    {"BFP", 60.0, 0.050, 0.060, 10.0, 1.0, 2, {0, 1}, {0.015, 0.010}, {+1, +1}},
    {"VA", 220.0, 0.025, 0.060, 10.0, 1.0, 1, {1, 0}, {0.010, 0.0}, {-1, 0}},
}};
constexpr std::array<CatMuscleRow, 6> kForelimb{{
    {"SF", 80.0, 0.035, 0.035, 10.0, 1.0, 1, {0, 0}, {0.015, 0.0}, {-1, 0}},
    {"SE", 80.0, 0.035, 0.055, 10.0, 1.0, 1, {0, 0}, {0.015, 0.0}, {+1, 0}},
    {"EF", 40.0, 0.025, 0.035, 10.0, 1.0, 1, {1, 0}, {0.010, 0.0}, {-1, 0}},
    {"EE", 90.0, 0.025, 0.050, 10.0, 1.0, 1, {1, 0}, {0.008, 0.0}, {+1, 0}},
    {"WF", 70.0, 0.020, 0.060, 10.0, 1.0, 1, {2, 0}, {0.006, 0.0}, {+1, 0}},
    {"WE", 40.0, 0.020, 0.060, 10.0, 1.0, 1, {2, 0}, {0.006, 0.0}, {-1, 0}},
}};

}  // namespace

std::array<double, kNumJoints> cat_reference_posture() {
  std::array<double, kNumJoints> q{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& ref = leg_is_forelimb(leg) ? kForelimbReferenceDeg : kHindlimbReferenceDeg;
    for (int k = 0; k < 3; ++k) q[3 * leg + k] = ref[k] * kDeg;
  }
  return q;
}

MuscleSpec cat_muscle(int leg, int k) {
  const CatMuscleRow& row = leg_is_forelimb(leg) ? kForelimb[k] : kHindlimb[k];
  const auto& ref = leg_is_forelimb(leg) ? kForelimbReferenceDeg : kHindlimbReferenceDeg;
  MuscleSpec m;
  m.name = row.name;
  m.leg = leg;
  m.params.f_max = row.f_max;
  m.params.l_opt = row.l_opt;
  m.params.l_slack = row.l_slack;
  m.params.v_max = row.v_max;
  m.geometry.num_crossings = row.num_crossings;
  for (int j = 0; j < row.num_crossings; ++j) {
    JointCrossing& c = m.geometry.crossings[j];
    c.joint = row.joint[j];
    c.r = row.r[j];
    c.arm = MomentArmKind::constant;
    c.phi_ref = ref[c.joint] * kDeg;
    c.phi_max = c.phi_ref;
    c.rho = row.rho;
    c.sign = row.sign[j];
  }
  return m;
}

MuscleSetSpec default_cat_muscle_set() {
  MuscleSetSpec spec;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < muscles_in_leg(leg); ++k) spec.muscles.push_back(cat_muscle(leg, k));
  }
  return spec;
}

}  // namespace felis::muscle
