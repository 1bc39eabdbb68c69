// Where a muscle pulls: the joints it crosses, its moment arms, and the MTU length they imply.
//
// Joint angle convention (binding for the whole project): a positive angle rotates the distal
// segment so that its distal end moves backward; zero = segment hanging straight down.
// A positive joint torque increases the joint angle.
//
// Per crossing j (docs/model.md (Muscles) "Geometry"):
//   arm         r_j(phi) = r                         (constant)
//               r_j(phi) = r cos(phi - phi_max)      (cosine)
//   torque      tau_j = sign_j * rho_j * r_j(phi_j) * F            (rho_scales_torque = true)
//   length      l_MTU = l_ref - sum_j sign_j * rho_j * D_j(phi_j), with
//               D_j = r (phi - phi_ref)                                   (constant)
//               D_j = r [sin(phi - phi_max) - sin(phi_ref - phi_max)]     (cosine)
// so that tau_j = -F dl_MTU/dphi_j (virtual work): a muscle shortens when the joint turns the way
// it pulls.
#pragma once

#include <array>

namespace felis::muscle {

enum class MomentArmKind { constant, cosine };

struct JointCrossing {
  int joint = 0;    // joint index within the leg: 0 hip/shoulder, 1 knee/elbow,
                    // 2 ankle/wrist
  double r = 0.01;  // m, moment arm (the peak arm for cosine)
  MomentArmKind arm = MomentArmKind::constant;
  double phi_ref = 0.0;  // rad, joint angle where this crossing adds no length (reference)
  double phi_max = 0.0;  // rad, angle of the largest arm (cosine arms only)
  double rho = 1.0;      // [-], pennation / path factor scaling the arm (Geyer's rho)
  int sign = 1;          // +1 / -1: the torque's sign on the joint angle
};

struct MuscleGeometry {
  std::array<JointCrossing, 2> crossings{};  // the first num_crossings are used
  int num_crossings = 1;                     // 1 (monoarticular) or 2 (biarticular)
  double l_ref = 0.0;             // m, l_MTU at the reference posture; <= 0 means l_slack + l_opt
  bool rho_scales_torque = true;  // true: tau = sign rho r F (virtual work holds exactly);
                                  // false: Geyer & Herr 2010, tau = sign r F (rho on length only)
};

// r_j(phi) [m] of one crossing (unsigned, without rho).
double moment_arm(const JointCrossing& c, double phi);

// l_MTU [m] from the leg's three joint angles [rad]; l_ref is the resolved reference length.
double mtu_length(const MuscleGeometry& g, double l_ref, const double leg_angles[3]);

// Adds the torques [N m] of an MTU force F [N] to leg_torques[0..2].
void add_joint_torques(const MuscleGeometry& g, const double leg_angles[3], double force,
                       double leg_torques[3]);

// l_ref resolved: g.l_ref if > 0, else l_slack + l_opt (Geyer's convention).
double reference_length(const MuscleGeometry& g, double l_slack, double l_opt);

}  // namespace felis::muscle
