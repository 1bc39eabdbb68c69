// Test-bench protocols for one MTU (the `kind: muscle` scenario): isometric and isokinetic runs,
// and sweeps that trace the force-length and force-velocity curves by running the MTU itself.
#pragma once

#include <vector>

#include "engine/muscle/mtu.hpp"

namespace felis::muscle {

struct BenchProtocol {
  enum Type { isometric, isokinetic };
  Type type = isometric;
  double l_mtu = 0.3;                // m, MTU length held in the isometric protocol
  double l_mtu_start = 0.3;          // m, MTU length at t = 0 in the isokinetic protocol
  double velocity = 0.0;             // m/s, isokinetic MTU velocity, + = lengthening
  double stimulation = 1.0;          // [-], stimulation step applied at t = 0 (held for the run)
  double initial_activation = 0.01;  // [-], A at t = 0; l_CE starts at equilibrium for it
};

struct BenchSample {
  double t = 0.0;      // s
  double stim = 0.0;   // [-], clipped stimulation
  double act = 0.0;    // [-]
  double l_mtu = 0.0;  // m
  double l_ce = 0.0;   // m
  double v_ce = 0.0;   // m/s, + lengthening
  double force = 0.0;  // N
};

// Runs the protocol for `duration` s with step dt; records t = 0, every `record_every`-th step
// (record_every < 1 is treated as 1) and always the final state. l_MTU is held constant within each
// step at its value at the start of the step.
std::vector<BenchSample> run_muscle_bench(const MuscleParams& p, const BenchProtocol& protocol,
                                          double duration, double dt, int record_every);

// One point of an MTU-measured force-length curve.
struct ForceLengthPoint {
  double l_mtu = 0.0;       // m, imposed MTU length
  double l_ce_norm = 0.0;   // [-], l_CE / l_opt after settling
  double force_norm = 0.0;  // [-], F / F_max after settling (active + passive)
};

// Isometric sweep: for each of n MTU lengths evenly spaced in [l_mtu_min, l_mtu_max], starts at
// A = 0.01, applies `stimulation` for `settle_time` s at dt, and reports the settled state.
std::vector<ForceLengthPoint> force_length_sweep(const MuscleParams& p, double l_mtu_min,
                                                 double l_mtu_max, int n, double stimulation,
                                                 double settle_time = 0.3, double dt = 0.0005);

// One point of an MTU-measured force-velocity curve.
struct ForceVelocityPoint {
  double mtu_velocity = 0.0;  // m/s, imposed MTU velocity (+ lengthening)
  double v_ce_norm = 0.0;     // [-], v_CE / (v_max l_opt) when l_CE crosses l_opt
  double force_norm = 0.0;    // [-], F / F_max at that instant
};

// Isokinetic sweep: for each of n MTU velocities evenly spaced in [v_min, v_max] (m/s), starts at
// equilibrium with A = stimulation and l_CE = l_opt (1 -+ lead) and ramps the MTU until l_CE
// crosses l_opt (where f_l = 1 and f_pe = 0, so F / F_max = A f_v). Points where l_CE never crosses
// l_opt within 2 s are skipped.
std::vector<ForceVelocityPoint> force_velocity_sweep(const MuscleParams& p, double v_min,
                                                     double v_max, int n, double stimulation,
                                                     double lead = 0.3, double dt = 0.0001);

}  // namespace felis::muscle
