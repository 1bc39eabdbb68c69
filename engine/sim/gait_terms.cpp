#include "engine/sim/gait_terms.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace felis::sim {

const char* gait_measure_name(GaitMeasure measure) {
  switch (measure) {
    case GaitMeasure::survival:
      return "survival";
    case GaitMeasure::steady_speed:
      return "steady_speed";
    case GaitMeasure::phase_error:
      return "phase_error";
    case GaitMeasure::duty_factor:
      return "duty_factor";
    case GaitMeasure::stride_length:
      return "stride_length";
    case GaitMeasure::cycle:
      return "cycle";
    case GaitMeasure::foot_clearance:
      return "foot_clearance";
    case GaitMeasure::cost_of_transport:
      return "cost_of_transport";
    case GaitMeasure::speed_fluctuation:
      return "speed_fluctuation";
    case GaitMeasure::pitch_fluctuation:
      return "pitch_fluctuation";
    case GaitMeasure::forward_fraction:
      return "forward_fraction";
    case GaitMeasure::short_liftoffs:
      return "short_liftoffs";
    case GaitMeasure::swing_duration:
      return "swing_duration";
    case GaitMeasure::speed_order:
      return "speed_order";
  }
  return "?";
}

const std::vector<GaitMeasure>& all_gait_measures() {
  static const std::vector<GaitMeasure> measures{
      GaitMeasure::survival,          GaitMeasure::steady_speed,
      GaitMeasure::phase_error,       GaitMeasure::duty_factor,
      GaitMeasure::stride_length,     GaitMeasure::cycle,
      GaitMeasure::foot_clearance,    GaitMeasure::cost_of_transport,
      GaitMeasure::speed_fluctuation, GaitMeasure::pitch_fluctuation,
      GaitMeasure::forward_fraction,  GaitMeasure::short_liftoffs,
      GaitMeasure::swing_duration,    GaitMeasure::speed_order};
  return measures;
}

bool is_per_leg(GaitMeasure measure) {
  return measure == GaitMeasure::duty_factor || measure == GaitMeasure::foot_clearance ||
         measure == GaitMeasure::short_liftoffs || measure == GaitMeasure::swing_duration;
}

double band_distance(double value, double lower, double upper) {
  if (std::isnan(value)) return std::numeric_limits<double>::infinity();
  if (value < lower) return lower - value;
  if (value > upper) return value - upper;
  return 0.0;
}

namespace {

double scalar_value(GaitMeasure measure, const GaitReading& r) {
  switch (measure) {
    case GaitMeasure::survival:
      return r.not_survived;
    case GaitMeasure::steady_speed:
      return r.steady_speed;
    case GaitMeasure::phase_error:
      return r.phase_error;
    case GaitMeasure::stride_length:
      return r.stride_length;
    case GaitMeasure::cycle:
      return r.cycle;
    case GaitMeasure::cost_of_transport:
      return r.cost_of_transport;
    case GaitMeasure::speed_fluctuation:
      return r.speed_fluctuation;
    case GaitMeasure::pitch_fluctuation:
      return r.pitch_fluctuation;
    case GaitMeasure::forward_fraction:
      return r.forward_fraction;
    default:
      throw std::logic_error("scalar_value of a per-leg or cross-scenario measure");
  }
}

const std::array<double, 4>& leg_values(GaitMeasure measure, const GaitReading& r) {
  switch (measure) {
    case GaitMeasure::duty_factor:
      return r.duty_factor;
    case GaitMeasure::foot_clearance:
      return r.foot_clearance;
    case GaitMeasure::short_liftoffs:
      return r.short_liftoffs;
    case GaitMeasure::swing_duration:
      return r.swing_duration;
    default:
      throw std::logic_error("leg_values of a scalar measure");
  }
}

double speed_shortfall(const GaitTerm& term, const std::vector<GaitReading>& readings) {
  return term.factor * readings.at(term.slower).steady_speed -
         readings.at(term.faster).steady_speed;
}

}  // namespace

double gait_term_value(const GaitTerm& term, const std::vector<GaitReading>& readings,
                       std::size_t scenario) {
  if (term.measure == GaitMeasure::speed_order) return speed_shortfall(term, readings);
  const GaitReading& r = readings.at(scenario);
  if (!is_per_leg(term.measure)) return scalar_value(term.measure, r);
  // The leg farthest outside the band (the first such leg on ties).
  const std::array<double, 4>& legs = leg_values(term.measure, r);
  std::size_t worst = 0;
  for (std::size_t leg = 1; leg < legs.size(); ++leg) {
    if (band_distance(legs[leg], term.lower, term.upper) >
        band_distance(legs[worst], term.lower, term.upper))
      worst = leg;
  }
  return legs[worst];
}

double gait_term_cost(const GaitTerm& term, const std::vector<GaitReading>& readings) {
  auto cost_of = [&](double value) {
    return term.weight *
           std::max(0.0, band_distance(value, term.lower, term.upper) - term.tolerance);
  };
  if (term.measure == GaitMeasure::speed_order) return cost_of(speed_shortfall(term, readings));
  double cost = 0.0;
  if (term.scenarios.empty()) {
    for (std::size_t s = 0; s < readings.size(); ++s)
      cost += cost_of(gait_term_value(term, readings, s));
  } else {
    for (std::size_t s : term.scenarios) cost += cost_of(gait_term_value(term, readings, s));
  }
  return cost;
}

}  // namespace felis::sim
