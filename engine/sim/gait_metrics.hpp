// Gait measures from per-leg stance series: duty factor, stride frequency, footfall phases.
#pragma once

#include <array>
#include <vector>

namespace felis::sim {

struct GaitMetrics {
  std::array<double, 4> duty_factor{};   // fraction of time in stance, legs LF RF LH RH
  double stride_frequency = 0.0;         // Hz, from the left hind leg's touch-downs (0: no stride)
  std::array<double, 4> phase_offset{};  // cycles in [0, 1): touch-down after LH's (LH itself 0)
  int strides = 0;                       // complete LH strides measured
};

// Whether a swing of `swing` seconds lasts at least `min_swing`. The sample times are sums of
// physics steps, so a swing of exactly min_swing (12 samples of 5 ms for 0.06 s) can come out a
// few ulp short; a 1 ns slack counts it, as the rule says.
inline bool lasts_at_least(double swing, double min_swing) { return swing >= min_swing - 1e-9; }

// `time` and each `stance[leg]` (1 stance, 0 swing) are sampled together; only samples at
// time >= from count. A touch-down is a 0 -> 1 transition that ends a swing of at least
// `min_swing` seconds (shorter unloadings are touch-down chatter, not steps; 0 counts every
// transition). The stride period is the median interval between LH touch-downs; each leg's phase
// is the circular mean of (its touch-down - LH's)/period over all strides in which it touched down.
GaitMetrics gait_metrics(const std::vector<double>& time,
                         const std::array<std::vector<double>, 4>& stance, double from,
                         double min_swing = 0.0);

// How far the footfalls are from a pattern: the sum over LF, RF and RH of the circular distance
// (cycles, each in [0, 0.5]) between the measured phase after LH and `target` (legs LF RF LH RH,
// LH's entry unused). With no stride measured every leg counts as half a cycle off (1.5).
double footfall_phase_error(const GaitMetrics& measured, const std::array<double, 4>& target);

}  // namespace felis::sim
