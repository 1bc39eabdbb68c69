// Gait measures for the optimiser's objective, each a pure function over plain sampled series of
// the measured window [measure_from, t_stop]: swings, toe clearance, cost of transport, speed
// steadiness. run_episode collects the series; the definitions are in docs/configuration.md
// ("Outputs") and docs/model.md ("Cost of transport").
#pragma once

#include <array>
#include <vector>

#include "engine/sim/gait_metrics.hpp"

namespace felis::sim {

struct SwingMeasures {
  std::array<double, 4> swing_duration{};  // s, mean over the swings of at least min_swing
  std::array<double, 4> foot_clearance{};  // m, mean over those swings (see swing_measures)
  std::array<int, 4> short_liftoffs{};     // lift-offs whose swing ended before min_swing
};

// `time`, `stance[leg]` (1 stance, 0 swing) and `toe_height[leg]` (m above the ground) are sampled
// together over the measured window. A swing runs from a lift-off (a 1 -> 0 transition, at the
// first swing sample) to the touch-down that ends it (the next 0 -> 1, at the first stance
// sample), both inside the series; its duration is the difference of those two sample times, as in
// gait_metrics. A swing of at least `min_swing` counts: its clearance is the highest toe sample
// from lift-off to touch-down minus the toe's height at the touch-down. A shorter one counts as a
// short lift-off. A swing still open at the end of the series counts as neither.
SwingMeasures swing_measures(const std::vector<double>& time,
                             const std::array<std::vector<double>, 4>& stance,
                             const std::array<std::vector<double>, 4>& toe_height,
                             double min_swing);

// The largest circular distance (cycles, in [0, 0.5]) over LF, RF and RH between the measured
// footfall phase after LH and `target` (legs LF RF LH RH); 0.5 when no stride was measured.
double phase_error_max(const GaitMetrics& measured, const std::array<double, 4>& target);

// sum_k effort[k] * interval / (mass g d), with effort[k] the sum over muscles of S^2 at sample k
// and d = max(torso_x.back() - torso_x.front(), min_distance): a cat that stays put or walks
// backwards gets a large finite value. 0 for an empty series.
double cost_of_transport(const std::vector<double>& effort, double interval,
                         const std::vector<double>& torso_x, double mass, double gravity,
                         double min_distance = 0.01);

// Root mean square of (forward_speed[k] - mean), m/s; 0 for an empty series.
double speed_fluctuation(const std::vector<double>& forward_speed, double mean);

// Root mean square of (pitch[k] - mean pitch), rad: how far the torso rocks nose up and down about
// its own mean attitude, whatever that mean is; 0 for an empty series.
double pitch_fluctuation(const std::vector<double>& pitch);

// Fraction of the consecutive windows of `window` seconds, the first starting at time.front(),
// whose mean forward speed (mean of the samples in [start, start + window)) is > 0. Only whole
// windows count: one whose end the series does not reach is left out. 0 without a whole window.
double forward_window_fraction(const std::vector<double>& time,
                               const std::vector<double>& forward_speed, double window = 0.05);

}  // namespace felis::sim
