// The paper's two optimisation objectives F1, F2 (eqs 28-33), as pure functions over plain
// accumulated series, plus an accumulator fed once per control sample. Both objectives are
// minimised. How each ambiguous equation is read: docs/model.md (Reflex laws).
#pragma once

#include <array>
#include <cstddef>

namespace felis::sim {

// Eq 33, f_osc = sum_t x''(t): a plain sum of accelerations telescopes to a velocity difference
// (times 1/dt), so the default sums magnitudes.
enum class OscillationMeasure {
  abs_sum,     // sum |x''(t)|            [m/s^2 summed over samples]
  square_sum,  // sum x''(t)^2
  signed_sum,  // sum x''(t), as printed
};

// Eq 30, f_stim = sum_t sum_legs sum_muscles S.
enum class StimulationMeasure {
  sample_sum,     // plain sum over control samples, as printed (scales with the sample rate)
  time_integral,  // sum of S dt [s]: the same number at any sample rate
};

// Eqs 28-29 penalise a distance condition printed "if f_DIS <= 1.2" with 2e4 (1.2 - f_DIS).
// Read literally, that rewards being far from the desired distance (f_DIS = |d_l - l_total|).
enum class DistancePenaltyRule {
  error_above_threshold,      // penalty 2e4 (f_DIS - 1.2) and +10 on F2 when f_DIS > 1.2 (default)
  travelled_below_threshold,  // penalty 2e4 (1.2 - l_total) and +10 when l_total <= 1.2 m
  printed,                    // penalty 2e4 (1.2 - f_DIS) and +10 when f_DIS <= 1.2, as printed
};

// Eq 29's factor (1 + t_STOP / t_MAX).
enum class FallFactor {
  printed,    // 1 + t_stop / t_max
  time_lost,  // 1 + (t_max - t_stop) / t_max: larger for an earlier fall
};

struct FitnessOptions {
  DistancePenaltyRule distance_rule = DistancePenaltyRule::error_above_threshold;
  OscillationMeasure oscillation = OscillationMeasure::abs_sum;
  StimulationMeasure stimulation = StimulationMeasure::sample_sum;
  FallFactor fall_factor = FallFactor::printed;
  double distance_threshold = 1.2;       // [m] the 1.2 of eqs 28-29
  double distance_penalty_gain = 2.0e4;  // [1/m] the 2 . 10^4 of eq 28
  double oscillation_penalty = 10.0;     // [-] the +10 of eq 29
  double fall_gain = 20.0;               // [1/s] the 20 of eq 31 (times in seconds)
  // d_l: with scale_desired_distance, d_l = desired_distance * t_max / reference_duration
  // (3 m in the paper's 5 s episode = 0.6 m/s); otherwise d_l = desired_distance.
  bool scale_desired_distance = false;
  double reference_duration = 5.0;  // [s]
  // Ours, not in the paper (0 = eqs 28-33 as printed): F1 += phase_gain * f_phase, where f_phase
  // is footfall_phase_error() against the CPG pattern's phases (docs/model.md, "Fitness").
  double phase_gain = 0.0;  // [1/cycle]
};

struct FitnessInputs {
  double t_max = 5.0;             // [s] planned episode duration
  double t_stop = 5.0;            // [s] time of the fall, or t_max when the animal did not fall
  double distance = 0.0;          // [m] l_total, forward distance travelled by the torso
  double desired_distance = 3.0;  // [m] d_l (eq 32) for a reference_duration episode
  double sum_stim = 0.0;          // eq 30 as accumulated (StimulationMeasure)
  double sum_torso_ax = 0.0;      // eq 33 as accumulated (OscillationMeasure) from torso x''
};

struct FitnessTerms {
  double f_stim = 0.0;   // eq 30
  double f_fall = 0.0;   // eq 31
  double f_dis = 0.0;    // eq 32 [m]
  double f_osc = 0.0;    // eq 33
  double f_phase = 0.0;  // ours: footfall phase error [cycles] (Summary::has_f_phase)
  double F1 = 0.0;       // eq 28
  double F2 = 0.0;       // eq 29
};

// d_l for an episode of t_max seconds (see FitnessOptions::scale_desired_distance).
double desired_distance(const FitnessInputs& in, const FitnessOptions& options);

// Eqs 28-32 from the accumulated sums.
FitnessTerms compute_fitness(const FitnessInputs& in, const FitnessOptions& options = {});

// Accumulates eqs 30 and 33 over an episode, one call per control sample.
class FitnessAccumulator {
 public:
  explicit FitnessAccumulator(FitnessOptions options = {}) : options_(options) {}

  // stimulations: every muscle's S at this sample; torso_ax: forward torso acceleration [m/s^2];
  // dt: sample period [s] (used by time_integral).
  void add_sample(const double* stimulations, std::size_t count, double torso_ax, double dt);
  template <std::size_t N>
  void add_sample(const std::array<double, N>& stimulations, double torso_ax, double dt) {
    add_sample(stimulations.data(), N, torso_ax, dt);
  }

  double sum_stim() const { return sum_stim_; }
  double sum_torso_ax() const { return sum_torso_ax_; }
  std::size_t samples() const { return samples_; }

  // The terms for an episode of t_max that stopped at t_stop after travelling `distance` m.
  FitnessTerms terms(double t_max, double t_stop, double distance,
                     double desired_distance = 3.0) const;
  const FitnessOptions& options() const { return options_; }

 private:
  FitnessOptions options_;
  double sum_stim_ = 0.0;
  double sum_torso_ax_ = 0.0;
  std::size_t samples_ = 0;
};

}  // namespace felis::sim
