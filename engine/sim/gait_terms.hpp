// The terms of the optimiser's gait objective (`objective: gait`, docs/optimize.md): each term
// reads one measure of each episode (or, for speed_order, of two episodes), and costs
//   weight x max(0, distance(value, [lower, upper]) - tolerance)
// where distance is how far the value lies outside the band (0 inside it). Pure functions over a
// plain reading of an episode's summary, so each term can be checked by hand.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace felis::sim {

struct Summary;

/// The measures of one episode that gait terms read (filled from sim::Summary by gait_reading).
struct GaitReading {
  double not_survived = 0.0;               ///< 1 - t_stop / duration (0: no fall)
  double steady_speed = 0.0;               ///< m/s, torso forward speed from measure_from on
  double phase_error = 0.0;                ///< cycles, largest footfall-phase error (LF, RF, RH)
  double stride_length = 0.0;              ///< m, steady speed x cycle
  double cycle = 0.0;                      ///< s, stride period (0: no stride)
  double cost_of_transport = 0.0;          ///< sum S^2 dt / (m g d) (docs/model.md)
  double speed_fluctuation = 0.0;          ///< m/s, rms of the forward speed about its mean
  double pitch_fluctuation = 0.0;          ///< rad, rms of the torso pitch about its mean
  double forward_fraction = 0.0;           ///< fraction of 50 ms windows moving forward
  std::array<double, 4> duty_factor{};     ///< per leg LF RF LH RH
  std::array<double, 4> foot_clearance{};  ///< m, per leg, mean swing clearance
  std::array<double, 4> short_liftoffs{};  ///< per leg, lift-offs shorter than min_swing
  std::array<double, 4> swing_duration{};  ///< s, per leg, mean swing of at least min_swing
};

/// The reading of an episode's summary.
GaitReading gait_reading(const Summary& summary);

/// What a term measures. Per-leg measures cost their worst leg.
enum class GaitMeasure {
  survival,           ///< not_survived; band [0, 0]
  steady_speed,       ///< m/s
  phase_error,        ///< cycles; band [0, 0]
  duty_factor,        ///< per leg
  stride_length,      ///< m
  cycle,              ///< s
  foot_clearance,     ///< m, per leg
  cost_of_transport,  ///< band [0, 0]: minimised
  speed_fluctuation,  ///< m/s; band [0, 0]: minimised
  pitch_fluctuation,  ///< rad; band [0, 0]: minimised
  forward_fraction,   ///< band [0.95, 1] by default ("no rocking")
  short_liftoffs,     ///< count per leg; band [0, 0]
  swing_duration,     ///< s, per leg (0 for a leg without a swing of min_swing)
  speed_order,        ///< across scenarios: factor x v(slower) - v(faster), m/s; band (-inf, 0]
};

/// "survival", "steady_speed", ... (as in YAML).
const char* gait_measure_name(GaitMeasure measure);
/// All measures, in the order above.
const std::vector<GaitMeasure>& all_gait_measures();
/// Whether the measure reads one value per leg.
bool is_per_leg(GaitMeasure measure);

/// One term of the gait objective (a YAML entry of `terms:`).
struct GaitTerm {
  GaitMeasure measure = GaitMeasure::survival;
  /// The scenarios (by position in the optimise file's list) it applies to; empty = all.
  /// speed_order ignores it.
  std::vector<std::size_t> scenarios;
  double lower = 0.0;  ///< The band [lower, upper] the value should lie in.
  double upper = 0.0;
  double tolerance = 0.0;  ///< Distance outside the band that costs nothing, default 0.
  double weight = 1.0;     ///< Cost per unit of distance, default 1.
  /// NSGA-II: false = its own objective, true = a constraint (a penalty added to every
  /// objective). CMA-ES sums every term either way.
  bool constraint = false;
  std::size_t faster = 0, slower = 0;  ///< speed_order: scenario positions.
  double factor = 1.0;                 ///< speed_order: v(faster) >= factor x v(slower).
  std::string label;                   ///< Its name in records, e.g. "steady_speed[walk]".
};

/// The distance of `value` outside [lower, upper] (0 inside).
double band_distance(double value, double lower, double upper);

/// The cost of one term over the readings of every scenario (in the optimise file's order).
double gait_term_cost(const GaitTerm& term, const std::vector<GaitReading>& readings);

/// The value a term measures in one reading (the worst leg's distance-relevant value for per-leg
/// measures: the leg farthest outside the band); for speed_order, the signed shortfall.
double gait_term_value(const GaitTerm& term, const std::vector<GaitReading>& readings,
                       std::size_t scenario);

}  // namespace felis::sim
