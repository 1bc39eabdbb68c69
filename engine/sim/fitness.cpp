#include "engine/sim/fitness.hpp"

#include <cmath>

namespace felis::sim {

double desired_distance(const FitnessInputs& in, const FitnessOptions& options) {
  if (!options.scale_desired_distance) return in.desired_distance;
  return in.desired_distance * in.t_max / options.reference_duration;
}

FitnessTerms compute_fitness(const FitnessInputs& in, const FitnessOptions& o) {
  FitnessTerms terms;
  terms.f_stim = in.sum_stim;                           // eq 30 (accumulated)
  terms.f_fall = o.fall_gain * (in.t_max - in.t_stop);  // eq 31: 20 (t_MAX - t_STOP)
  const double d_l = desired_distance(in, o);
  terms.f_dis = std::sqrt((d_l - in.distance) * (d_l - in.distance));  // eq 32
  terms.f_osc = in.sum_torso_ax;                                       // eq 33 (accumulated)

  // The distance condition of eqs 28-29 and the size of its penalty on F1.
  bool penalised = false;
  double shortfall = 0.0;
  switch (o.distance_rule) {
    case DistancePenaltyRule::error_above_threshold:
      penalised = terms.f_dis > o.distance_threshold;
      shortfall = terms.f_dis - o.distance_threshold;
      break;
    case DistancePenaltyRule::travelled_below_threshold:
      penalised = in.distance <= o.distance_threshold;
      shortfall = o.distance_threshold - in.distance;
      break;
    case DistancePenaltyRule::printed:
      penalised = terms.f_dis <= o.distance_threshold;
      shortfall = o.distance_threshold - terms.f_dis;
      break;
  }
  // Eq 28: F1 = f_STIM + f_FALL [+ 2 . 10^4 . shortfall]
  terms.F1 = terms.f_stim + terms.f_fall + (penalised ? o.distance_penalty_gain * shortfall : 0.0);
  // Eq 29: F2 = f_OSC (1 + t_STOP / t_MAX) [+ 10]
  const double time_ratio = o.fall_factor == FallFactor::printed
                                ? in.t_stop / in.t_max
                                : (in.t_max - in.t_stop) / in.t_max;
  terms.F2 = terms.f_osc * (1.0 + time_ratio) + (penalised ? o.oscillation_penalty : 0.0);
  return terms;
}

void FitnessAccumulator::add_sample(const double* stimulations, std::size_t count, double torso_ax,
                                    double dt) {
  double total = 0.0;
  for (std::size_t i = 0; i < count; ++i) total += stimulations[i];
  // Eq 30: sum over legs and muscles, then over samples (or integrated over time).
  sum_stim_ += options_.stimulation == StimulationMeasure::time_integral ? total * dt : total;
  // Eq 33: sum over samples of the torso's forward acceleration, per OscillationMeasure.
  switch (options_.oscillation) {
    case OscillationMeasure::abs_sum:
      sum_torso_ax_ += std::abs(torso_ax);
      break;
    case OscillationMeasure::square_sum:
      sum_torso_ax_ += torso_ax * torso_ax;
      break;
    case OscillationMeasure::signed_sum:
      sum_torso_ax_ += torso_ax;
      break;
  }
  ++samples_;
}

FitnessTerms FitnessAccumulator::terms(double t_max, double t_stop, double distance,
                                       double desired) const {
  FitnessInputs in;
  in.t_max = t_max;
  in.t_stop = t_stop;
  in.distance = distance;
  in.desired_distance = desired;
  in.sum_stim = sum_stim_;
  in.sum_torso_ax = sum_torso_ax_;
  return compute_fitness(in, options_);
}

}  // namespace felis::sim
