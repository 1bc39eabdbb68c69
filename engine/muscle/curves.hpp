// Normalised Hill-type muscle curves of Geyer & Herr (2010), as used by every MTU in felis.
//
// Normalised quantities (docs/model.md (Muscles), "Curves"):
//   l   = l_CE / l_opt                        fibre length
//   v   = v_CE / (l_opt * v_max)              fibre velocity, v < 0 shortening, v > 0 lengthening
//   eps = (l_SE - l_slack) / l_slack          tendon strain
// Every curve returns a force normalised by F_max. The hot functions are inline: the MTU evaluates
// them several times per muscle per physics step.
#pragma once

#include <cmath>

namespace felis::muscle {

// Shape constants of the curves. Defaults are Geyer & Herr (2010), Table/Appendix.
struct CurveParams {
  double width = 0.56;                       // w [l_opt], width of the force-length bell
  double log_residual = -2.995732273553991;  // c [-] = ln(0.05): f_l(1 +- w) = 0.05
  double shortening_curvature = 5.0;         // K [-], shape of the shortening f_v branch
  double eccentric_enhancement = 1.5;        // N [-], f_v at v = +1 (lengthening)
  double lengthening_shape = 7.56;           // [-], factor in 1 + 7.56 K v (Geyer & Herr 2010)
  double tendon_reference_strain = 0.04;     // eps_ref [-], tendon strain at F = F_max
  double lengthening_velocity_cap = 2.0;     // [v_max], largest lengthening v the inverse f_v
                                             // returns (the Geyer branch has a vertical
                                             // asymptote, see force_velocity_inverse)
};

// Force-length relation f_l(l) = exp(c |(l - 1)/w|^3)            (Geyer & Herr 2010, eq. A.4)
inline double force_length(double l, const CurveParams& p) {
  const double x = std::fabs((l - 1.0) / p.width);
  return std::exp(p.log_residual * x * x * x);
}

// d f_l / d l.
inline double force_length_slope(double l, const CurveParams& p) {
  const double u = (l - 1.0) / p.width;
  const double f = std::exp(p.log_residual * std::fabs(u * u * u));
  // d/dl |u|^3 = 3 u |u| / w
  return f * p.log_residual * 3.0 * u * std::fabs(u) / p.width;
}

// Force-velocity relation f_v(v)                                 (Geyer & Herr 2010, eq. A.5)
//   shortening  v < 0: f_v = (1 + v) / (1 - K v)       (0 at v = -1, clamped to 0 below)
//   lengthening v >= 0: f_v = N + (N - 1)(v - 1) / (1 + 7.56 K v)
inline double force_velocity(double v, const CurveParams& p) {
  const double K = p.shortening_curvature;
  const double N = p.eccentric_enhancement;
  if (v < 0.0) {
    if (v <= -1.0) return 0.0;
    return (1.0 + v) / (1.0 - K * v);
  }
  return N + (N - 1.0) * (v - 1.0) / (1.0 + p.lengthening_shape * K * v);
}

// f_v at the lengthening cap: the largest force ratio the inverse maps below the cap.
inline double force_velocity_at_cap(const CurveParams& p) {
  return force_velocity(p.lengthening_velocity_cap, p);
}

// Exact algebraic inverse of force_velocity, v = f_v^{-1}(f), derived in docs/model.md (Muscles):
//   f < 1 (shortening):  f (1 - K v) = 1 + v            ->  v = (f - 1) / (1 + K f)
//   f >= 1 (lengthening): (f - N)(1 + a v) = (N - 1)(v - 1), a = 7.56 K
//                                                         ->  v = (f - 1) / ((N - 1) + a (N - f))
// The lengthening branch tends to f_inf = N + (N - 1)/a as v -> inf; the result is clamped to
// [-1, lengthening_velocity_cap] so it is finite for every f (f <= 0 gives -1).
inline double force_velocity_inverse(double f, const CurveParams& p) {
  const double K = p.shortening_curvature;
  const double N = p.eccentric_enhancement;
  if (f < 1.0) {
    if (f <= 0.0) return -1.0;
    return (f - 1.0) / (1.0 + K * f);
  }
  const double denominator = (N - 1.0) + p.lengthening_shape * K * (N - f);
  const double cap = p.lengthening_velocity_cap;
  if (denominator <= 0.0) return cap;
  const double v = (f - 1.0) / denominator;
  return v < cap ? v : cap;
}

// d v / d f of force_velocity_inverse (0 where the result is clamped).
inline double force_velocity_inverse_slope(double f, const CurveParams& p) {
  const double K = p.shortening_curvature;
  const double N = p.eccentric_enhancement;
  if (f < 1.0) {
    if (f <= 0.0) return 0.0;
    const double d = 1.0 + K * f;
    return (1.0 + K) / (d * d);
  }
  const double a = p.lengthening_shape * K;
  const double denominator = (N - 1.0) + a * (N - f);
  if (denominator <= 0.0) return 0.0;
  if ((f - 1.0) / denominator >= p.lengthening_velocity_cap) return 0.0;
  return (N - 1.0) * (1.0 + a) / (denominator * denominator);
}

// Series elastic (tendon) f_se(eps) = (eps / eps_ref)^2 for eps > 0, else 0   (eq. A.2)
inline double tendon_force(double eps, const CurveParams& p) {
  if (eps <= 0.0) return 0.0;
  const double x = eps / p.tendon_reference_strain;
  return x * x;
}

// d f_se / d eps.
inline double tendon_force_slope(double eps, const CurveParams& p) {
  if (eps <= 0.0) return 0.0;
  return 2.0 * eps / (p.tendon_reference_strain * p.tendon_reference_strain);
}

// Parallel elastic f_pe(l) = ((l - 1) / w)^2 for l > 1, else 0; f_pe(1 + w) = 1   (eq. A.6)
inline double parallel_force(double l, const CurveParams& p) {
  if (l <= 1.0) return 0.0;
  const double x = (l - 1.0) / p.width;
  return x * x;
}

inline double parallel_force_slope(double l, const CurveParams& p) {
  if (l <= 1.0) return 0.0;
  return 2.0 * (l - 1.0) / (p.width * p.width);
}

// Buffer elasticity f_be(l) = ((l - (1 - w)) / (w / 2))^2 for l < 1 - w, else 0   (eq. A.7)
// (fires below l = 1 - w = 0.44 with the defaults; one public port wrongly uses 0.2).
inline double buffer_force(double l, const CurveParams& p) {
  const double l_min = 1.0 - p.width;
  if (l >= l_min) return 0.0;
  const double x = (l - l_min) / (0.5 * p.width);
  return x * x;
}

inline double buffer_force_slope(double l, const CurveParams& p) {
  const double l_min = 1.0 - p.width;
  if (l >= l_min) return 0.0;
  const double half = 0.5 * p.width;
  return 2.0 * (l - l_min) / (half * half);  // negative: resists further shortening
}

// Asymptote of the lengthening f_v branch, N + (N - 1) / (7.56 K) (= 1.5132 with defaults).
double force_velocity_asymptote(const CurveParams& p);

// True when every constant is in its valid range (positive widths/strains, N > 1, K > 0, ...).
bool curve_params_valid(const CurveParams& p);

}  // namespace felis::muscle
