#include "engine/muscle/mtu.hpp"

#include <algorithm>
#include <cmath>

namespace felis::muscle {
namespace {

// Floor of the contractile denominator A f_l + f_pe: keeps the ratio finite when the CE is far
// off its optimum at minimal activation (f_l ~ 1e-25 at l = 3).
constexpr double kMinDenominator = 1e-12;

// Constants of one step, computed once so that an evaluation needs only two divisions.
struct StepConstants {
  double act = 0.0;          // activation for this substep
  double l_mtu = 0.0;        // m
  double inv_l_slack = 0.0;  // 1/m
  double opt_over_slack = 0.0;
  double inv_width = 0.0;
};

inline StepConstants step_constants(const MtuConstants& c, double act, double l_mtu) {
  return StepConstants{act, l_mtu, c.inv_l_slack, c.opt_over_slack, c.inv_width};
}

// Fibre velocity (normalised, v_max l_opt units) at normalised fibre length x, and dv/dx.
struct VelocityAt {
  double v = 0.0;
  double dv_dx = 0.0;
};

inline VelocityAt velocity_at(const MuscleParams& p, const StepConstants& k, double x) {
  const CurveParams& c = p.curves;
  const double K = c.shortening_curvature;
  const double N = c.eccentric_enhancement;
  const double eps = (k.l_mtu - p.l_slack) * k.inv_l_slack - k.opt_over_slack * x;
  const double u = (x - 1.0) * k.inv_width;
  const double f_l = std::exp(c.log_residual * std::fabs(u * u * u));  // eq. A.4
  const double f_pe = parallel_force(x, c);
  const double den = std::max(k.act * f_l + f_pe, kMinDenominator);
  const double inv_den = 1.0 / den;
  const double f = (tendon_force(eps, c) + buffer_force(x, c)) * inv_den;  // force balance
  // v = f_v^{-1}(f) and dv/df, as force_velocity_inverse(_slope) but with one division.
  VelocityAt out;
  double g_slope = 0.0;
  if (f < 1.0) {
    if (f <= 0.0) {
      out.v = -1.0;
    } else {
      const double inv_d = 1.0 / (1.0 + K * f);
      out.v = (f - 1.0) * inv_d;
      g_slope = (1.0 + K) * inv_d * inv_d;
    }
  } else {
    const double a = c.lengthening_shape * K;
    const double d = (N - 1.0) + a * (N - f);
    const double cap = c.lengthening_velocity_cap;
    if (d <= 0.0 || (f - 1.0) >= cap * d) {
      out.v = cap;
    } else {
      const double inv_d = 1.0 / d;
      out.v = (f - 1.0) * inv_d;
      g_slope = (N - 1.0) * (1.0 + a) * inv_d * inv_d;
    }
  }
  if (g_slope > 0.0) {
    const double dnum = -tendon_force_slope(eps, c) * k.opt_over_slack + buffer_force_slope(x, c);
    const double f_l_slope = f_l * c.log_residual * 3.0 * u * std::fabs(u) * k.inv_width;
    const double dden = k.act * f_l_slope + parallel_force_slope(x, c);
    out.dv_dx = g_slope * (dnum - f * dden) * inv_den;
  }
  return out;
}

// Backward Euler on x = l_CE / l_opt over h: solve R(x) = x - x0 - h v_max v(x) = 0.
// v is bounded in [-1, cap], so R(x0 - h v_max) <= 0 <= R(x0 + h v_max cap): a root is always
// bracketed. Starting from the predictor x_guess, Newton steps are used while they stay inside the
// bracket; otherwise regula falsi between evaluated bracket ends, or bisection.
inline double implicit_substep(const MuscleParams& p, const StepConstants& k, double x0,
                               double x_guess, double h) {
  const double hv = h * p.v_max;
  double lo = x0 - hv;
  double hi = x0 + hv * p.curves.lengthening_velocity_cap;
  double r_lo = 0.0, r_hi = 0.0;
  bool lo_known = false, hi_known = false;
  double x = std::clamp(x_guess, lo, hi);
  const double tol = p.numerics.newton_tolerance;
  for (int it = 0; it < p.numerics.max_newton_iterations; ++it) {
    const VelocityAt e = velocity_at(p, k, x);
    const double r = x - x0 - hv * e.v;
    if (r == 0.0) return x;
    if (r < 0.0) {
      lo = x;
      r_lo = r;
      lo_known = true;
    } else {
      hi = x;
      r_hi = r;
      hi_known = true;
    }
    const double dr = 1.0 - hv * e.dv_dx;
    double next = (dr > 0.0) ? x - r / dr : lo - 1.0;  // lo - 1: rejected below
    if (!(next > lo && next < hi)) {
      next = (lo_known && hi_known) ? lo - r_lo * (hi - lo) / (r_hi - r_lo) : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    }
    if (std::fabs(next - x) < tol || hi - lo < tol) return next;  // converged
    x = next;
  }
  return x;
}

inline double explicit_substep(const MuscleParams& p, const StepConstants& k, double x0, double h) {
  const VelocityAt e = velocity_at(p, k, x0);
  return x0 + h * p.v_max * e.v;
}

inline double clamp_fibre(const MuscleParams& p, double x, bool* clamped) {
  if (x < p.numerics.l_ce_min) {
    *clamped = true;
    return p.numerics.l_ce_min;
  }
  if (x > p.numerics.l_ce_max) {
    *clamped = true;
    return p.numerics.l_ce_max;
  }
  return x;
}

}  // namespace

double clip_stimulation(double stim, const MuscleParams& p) {
  if (!std::isfinite(stim)) return p.min_activation;
  return std::clamp(stim, p.min_activation, 1.0);
}

double activation_after(double act, double stim, double dt, const MuscleParams& p) {
  const double tau = stim > act ? p.tau_act : p.tau_deact;
  return stim + (act - stim) * std::exp(-dt / tau);  // solves dA/dt = (S - A)/tau exactly
}

MtuBalance force_balance(const MuscleParams& p, double act, double l_ce, double l_mtu) {
  const CurveParams& c = p.curves;
  const double x = l_ce / p.l_opt;
  MtuBalance b;
  b.f_l = force_length(x, c);
  b.f_pe = parallel_force(x, c);
  b.f_be = buffer_force(x, c);
  b.f_se = tendon_force((l_mtu - l_ce - p.l_slack) / p.l_slack, c);
  b.f_v = (b.f_se + b.f_be) / std::max(act * b.f_l + b.f_pe, kMinDenominator);
  b.v_ce_norm = force_velocity_inverse(b.f_v, c);
  return b;
}

double equilibrium_fibre_length(const MuscleParams& p, double l_mtu, double act, bool* clamped) {
  // residual(x) = f_se + f_be - (A f_l + f_pe); positive means the CE is pulled longer.
  auto residual = [&](double x) {
    const MtuBalance b = force_balance(p, act, x * p.l_opt, l_mtu);
    return b.f_se + b.f_be - (act * b.f_l + b.f_pe);
  };
  double lo = p.numerics.l_ce_min;
  double hi = p.numerics.l_ce_max;
  bool hit_clamp = false;
  double x;
  if (residual(lo) <= 0.0) {
    x = lo;
    hit_clamp = true;
  } else if (residual(hi) >= 0.0) {
    x = hi;
    hit_clamp = true;
  } else {
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (residual(mid) > 0.0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    x = 0.5 * (lo + hi);
  }
  if (clamped) *clamped = hit_clamp;
  return x * p.l_opt;
}

MuscleState equilibrium_state(const MuscleParams& p, double l_mtu, double act) {
  MuscleState s;
  s.act = clip_stimulation(act, p);
  s.stim = s.act;
  s.l_ce = equilibrium_fibre_length(p, l_mtu, s.act, &s.clamped);
  s.v_ce = 0.0;
  s.v_se = 0.0;
  s.l_mtu = l_mtu;
  s.force = p.f_max * tendon_force((l_mtu - s.l_ce - p.l_slack) / p.l_slack, p.curves);
  return s;
}

void step_mtu(const MuscleParams& p, double dt, double stim, double l_mtu, MuscleState& s) {
  const double tau = clip_stimulation(stim, p) > s.act ? p.tau_act : p.tau_deact;
  step_mtu(p, dt, stim, l_mtu, std::exp(-dt / tau), s);
}

namespace {

// The state of one step_mtu call between its parts.
struct StepWork {
  bool clamped = false;
  double l_mtu = 0.0;
  double x_start = 0.0;
  double x = 0.0;
  double S = 0.0, A = 0.0, A_start = 0.0;
  bool implicit = true;
  int n = 1;
  double h = 0.0;
  double sub_decay = 0.0;
  bool have_previous = false;
  double dx_predicted = 0.0;
  StepConstants k;
};

// The start of a step: inputs checked, substeps chosen, predictor set. False: nothing to do.
inline bool begin_step(const MuscleParams& p, const MtuConstants& c, double dt, double stim,
                       double l_mtu, double decay, const MuscleState& s, StepWork& w) {
  w.clamped = false;
  if (!(dt > 0.0) || !std::isfinite(dt)) return false;
  const double inv_l_opt = c.inv_l_opt;
  const bool finite_start = std::isfinite(s.l_ce);
  w.x_start = finite_start ? s.l_ce * inv_l_opt : 1.0;
  if (!finite_start) w.clamped = true;
  if (!std::isfinite(l_mtu)) {
    l_mtu = s.l_ce + p.l_slack;  // garbage in: treat the tendon as slack, flag it
    w.clamped = true;
  }
  w.l_mtu = l_mtu;
  w.S = clip_stimulation(stim, p);
  w.A = std::isfinite(s.act) ? std::clamp(s.act, p.min_activation, 1.0) : p.min_activation;
  w.x = clamp_fibre(p, w.x_start, &w.clamped);

  w.A_start = w.A;
  w.implicit = p.numerics.integrator == MtuIntegrator::implicit_euler;
  const double max_h = w.implicit ? p.numerics.max_substep : p.numerics.explicit_max_substep;
  w.n = dt <= max_h * (1.0 + 1e-9) ? 1 : static_cast<int>(std::ceil(dt / max_h - 1e-9));
  w.h = w.n == 1 ? dt : dt / w.n;  // (x / 1 == x: no division for the usual single substep)
  // Per-substep activation decay factor exp(-h/tau) from the step's exp(-dt/tau).
  w.sub_decay = w.n == 1 ? decay : std::pow(decay, 1.0 / w.n);
  // Predictor: the tendon keeps stretching at its rate of the last step (v_se), the fibre takes
  // the rest of the MTU's length change. Exact for steady motion; Newton corrects the rest.
  w.have_previous = std::isfinite(s.l_mtu) && s.l_mtu != 0.0 && std::isfinite(s.v_se);
  if (w.have_previous) {
    const double dx = ((l_mtu - s.l_mtu) - s.v_se * dt) * inv_l_opt;
    w.dx_predicted = w.n == 1 ? dx : dx / w.n;
  } else {
    w.dx_predicted = 0.0;
  }
  w.k = step_constants(c, w.A, l_mtu);
  return true;
}

// Activation at the end of a substep (exact for constant S); backward Euler uses it.
inline void advance_activation(StepWork& w) { w.A = w.S + (w.A - w.S) * w.sub_decay; }

inline void end_substep(const MuscleParams& p, StepWork& w) {
  w.A_start = w.A;
  w.x = clamp_fibre(p, w.x, &w.clamped);
}

inline void run_substeps(const MuscleParams& p, StepWork& w) {
  for (int sub = 0; sub < w.n; ++sub) {
    advance_activation(w);
    if (w.implicit) {
      // Backward Euler uses the end-of-substep activation; forward Euler the start one.
      w.k.act = w.A;
      w.x = implicit_substep(p, w.k, w.x, w.x + w.dx_predicted, w.h);
    } else {
      w.k.act = w.A_start;
      w.x = explicit_substep(p, w.k, w.x, w.h);
    }
    end_substep(p, w);
  }
}

inline void finish_step(const MuscleParams& p, double inv_dt, const StepWork& w, MuscleState& s) {
  const double eps = (w.l_mtu - p.l_slack) * w.k.inv_l_slack - w.k.opt_over_slack * w.x;
  s.act = w.A;
  s.stim = w.S;
  s.v_ce = (w.x - w.x_start) * p.l_opt * inv_dt;
  s.v_se = w.have_previous ? (w.l_mtu - s.l_mtu) * inv_dt - s.v_ce : 0.0;
  s.l_ce = w.x * p.l_opt;
  s.force = p.f_max * tendon_force(eps, p.curves);
  s.l_mtu = w.l_mtu;
  s.clamped = w.clamped;
}

}  // namespace

void step_mtu(const MuscleParams& p, double dt, double stim, double l_mtu, double decay,
              MuscleState& s) {
  step_mtu(p, mtu_constants(p), dt, stim, l_mtu, decay, s);
}

MtuConstants mtu_constants(const MuscleParams& p) {
  return MtuConstants{1.0 / p.l_opt, 1.0 / p.l_slack, p.l_opt / p.l_slack, 1.0 / p.curves.width};
}

void step_mtu(const MuscleParams& p, const MtuConstants& c, double dt, double stim, double l_mtu,
              double decay, MuscleState& s) {
  StepWork w;
  if (!begin_step(p, c, dt, stim, l_mtu, decay, s, w)) return;
  run_substeps(p, w);
  finish_step(p, 1.0 / dt, w, s);
}

}  // namespace felis::muscle
