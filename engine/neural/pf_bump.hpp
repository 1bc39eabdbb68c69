// Pattern-formation output bump, paper eq 1:
//   PF = exp(log(0.5) * (|pf - mu| / (mu * w))^3),  mu = (30 - phi) / 30,  w = psi / 50.
// PF peaks (1) at pf = mu and is exactly 0.5 at pf = mu (1 -/+ w), so the half-height window is
// [mu (1 - w), mu (1 + w)] in units of pf (see pattern_formation.hpp for how pf is normalised).
#pragma once

namespace felis::neural {

// mu = (30 - phi) / 30 (eq 1): the bump centre in pf units; phi is "activation time" (Table I).
double pf_bump_centre(double phi);

// w = psi / 50 (eq 1): the relative half-width of the bump; psi is "duration" (Table I).
double pf_bump_relative_width(double psi);

// Eq 1. Returns 0 when mu * w <= 0 (the bump is undefined there; Table I ranges never reach it).
double pf_bump(double pf, double mu, double w);

// The half-height window of eq 1: PF(pf) >= 0.5 exactly for pf in [lower, upper].
struct PfHalfHeightWindow {
  double lower = 0.0;  // mu (1 - w), pf units
  double upper = 0.0;  // mu (1 + w), pf units
};
PfHalfHeightWindow pf_half_height_window(double mu, double w);

}  // namespace felis::neural
