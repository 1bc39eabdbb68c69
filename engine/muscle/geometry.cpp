#include "engine/muscle/geometry.hpp"

#include <cmath>

namespace felis::muscle {

double moment_arm(const JointCrossing& c, double phi) {
  if (c.arm == MomentArmKind::cosine) return c.r * std::cos(phi - c.phi_max);
  return c.r;
}

// Integral of r_j(phi) from phi_ref to phi.
static double arm_integral(const JointCrossing& c, double phi) {
  if (c.arm == MomentArmKind::cosine) {
    return c.r * (std::sin(phi - c.phi_max) - std::sin(c.phi_ref - c.phi_max));
  }
  return c.r * (phi - c.phi_ref);
}

double mtu_length(const MuscleGeometry& g, double l_ref, const double leg_angles[3]) {
  double l = l_ref;
  for (int j = 0; j < g.num_crossings; ++j) {
    const JointCrossing& c = g.crossings[j];
    l -= c.sign * c.rho * arm_integral(c, leg_angles[c.joint]);
  }
  return l;
}

void add_joint_torques(const MuscleGeometry& g, const double leg_angles[3], double force,
                       double leg_torques[3]) {
  for (int j = 0; j < g.num_crossings; ++j) {
    const JointCrossing& c = g.crossings[j];
    const double arm = moment_arm(c, leg_angles[c.joint]) * (g.rho_scales_torque ? c.rho : 1.0);
    leg_torques[c.joint] += c.sign * arm * force;
  }
}

double reference_length(const MuscleGeometry& g, double l_slack, double l_opt) {
  return g.l_ref > 0.0 ? g.l_ref : l_slack + l_opt;
}

}  // namespace felis::muscle
