// One Hill-type muscle-tendon unit (Geyer & Herr 2010): activation dynamics, contractile element
// (CE) with parallel (PE) and buffer (BE) elasticity in series with a tendon (SE).
//
// Per step: activation follows dA/dt = (S - A) / tau (exact exponential update for the step); the
// force balance f_v = (f_se + f_be) / (A f_l + f_pe) is solved for the fibre velocity through the
// exact inverse of f_v; l_CE is integrated (backward Euler by default, see MtuNumerics and
// docs/model.md (Muscles) "Integration"). The MTU force is the tendon force F = F_max f_se.
#pragma once

#include "engine/muscle/curves.hpp"

namespace felis::muscle {

enum class MtuIntegrator {
  implicit_euler,  // backward Euler on l_CE, safeguarded Newton; stable for every input and step
  explicit_euler,  // forward Euler on l_CE with substeps <= explicit_max_substep (Geyer's ports)
};

// Numerical settings of the MTU integration. The defaults are stable at dt = 0.5, 1 and 2 ms.
struct MtuNumerics {
  MtuIntegrator integrator = MtuIntegrator::implicit_euler;
  double max_substep = 0.001;            // s, implicit: substeps n = ceil(dt / max_substep)
  double explicit_max_substep = 0.0001;  // s, explicit: n = ceil(dt / explicit_max_substep)
  double l_ce_min = 0.1;                 // l_opt, fibre length clamp (flagged in the state)
  double l_ce_max = 3.0;                 // l_opt, fibre length clamp (flagged in the state)
  double newton_tolerance = 1e-6;        // l_opt, Newton step size at which l_CE is accepted
  int max_newton_iterations = 40;        // per substep (bisection fallback guarantees progress)
};

struct MuscleParams {
  double f_max = 1000.0;         // N, maximal isometric force F_max
  double l_opt = 0.1;            // m, optimal fibre length
  double l_slack = 0.2;          // m, tendon slack length
  double v_max = 12.0;           // l_opt/s, maximal shortening velocity (positive number)
  double tau_act = 0.01;         // s, activation time constant while S > A (rise)
  double tau_deact = 0.01;       // s, time constant while S < A (decay; some ports use 0.04)
  double min_activation = 0.01;  // [-], S is clipped to [min_activation, 1]; A starts here
  CurveParams curves;            // normalised curve shapes (Geyer defaults)
  MtuNumerics numerics;          // integration settings
};

struct MuscleState {
  double act = 0.01;     // [-], activation A
  double l_ce = 0.0;     // m, fibre length (set it with equilibrium_state before stepping)
  double v_ce = 0.0;     // m/s, fibre velocity over the last step, + = lengthening
  double force = 0.0;    // N, MTU (tendon) force, >= 0
  double stim = 0.01;    // [-], clipped stimulation used in the last step
  double l_mtu = 0.0;    // m, MTU length of the last step (Newton predictor; 0 = unknown)
  double v_se = 0.0;     // m/s, tendon velocity over the last step (Newton predictor)
  bool clamped = false;  // true if l_CE hit a clamp (or an input was non-finite) in the last step
};

// The force balance at one state: every element's normalised force and the implied velocity.
struct MtuBalance {
  double f_l = 0.0;        // [-] force-length factor
  double f_pe = 0.0;       // [-] parallel elastic force / F_max
  double f_be = 0.0;       // [-] buffer force / F_max
  double f_se = 0.0;       // [-] tendon force / F_max
  double f_v = 0.0;        // [-] (f_se + f_be) / (A f_l + f_pe), the required f_v
  double v_ce_norm = 0.0;  // [v_max l_opt] f_v^{-1}(f_v), clamped to [-1, cap]
};

// S clipped to [min_activation, 1] (non-finite S -> min_activation).
double clip_stimulation(double stim, const MuscleParams& p);

// Exact solution of dA/dt = (S - A)/tau over dt for a constant S: S + (A - S) exp(-dt/tau).
double activation_after(double act, double stim, double dt, const MuscleParams& p);

// Force balance at (A, l_CE, l_MTU). l_ce and l_mtu in metres.
MtuBalance force_balance(const MuscleParams& p, double act, double l_ce, double l_mtu);

// l_CE [m] at static equilibrium (v_CE = 0: f_se + f_be = A f_l + f_pe) for l_MTU and A, by
// bisection on [l_ce_min, l_ce_max] l_opt. Sets *clamped when no root lies inside that range.
double equilibrium_fibre_length(const MuscleParams& p, double l_mtu, double act,
                                bool* clamped = nullptr);

// A state resting at static equilibrium for l_MTU and A (force = tendon force there, v_ce = 0).
MuscleState equilibrium_state(const MuscleParams& p, double l_mtu, double act);

// Advances the state by dt [s] under stimulation stim and a constant MTU length l_mtu [m].
// Never produces NaN; l_CE stays in [l_ce_min, l_ce_max] l_opt.
void step_mtu(const MuscleParams& p, double dt, double stim, double l_mtu, MuscleState& s);

// The same with the activation decay factor exp(-dt / tau) supplied by the caller (tau = tau_act
// if clip(stim) > act, else tau_deact), so that a set of muscles sharing dt and tau needs no exp.
void step_mtu(const MuscleParams& p, double dt, double stim, double l_mtu, double decay,
              MuscleState& s);

// A muscle's fixed reciprocals, as step_mtu computes them each step (a muscle set keeps them).
struct MtuConstants {
  double inv_l_opt = 0.0;       // 1 / l_opt
  double inv_l_slack = 0.0;     // 1 / l_slack
  double opt_over_slack = 0.0;  // l_opt / l_slack
  double inv_width = 0.0;       // 1 / curves.width
};
MtuConstants mtu_constants(const MuscleParams& p);

// The same with the muscle's constants precomputed (c = mtu_constants(p)): the same numbers with
// four divisions fewer a step.
void step_mtu(const MuscleParams& p, const MtuConstants& c, double dt, double stim, double l_mtu,
              double decay, MuscleState& s);

}  // namespace felis::muscle
