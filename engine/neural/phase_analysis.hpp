// Period and phase measurement on sampled signals or event times (zero crossings, touch-downs).
// Used for the rhythm generator tests and reused for gait metrics (duty factor aside).
#pragma once

#include <limits>
#include <vector>

namespace felis::neural {

// Times (s) at which x crosses `level` from below (x[k-1] < level <= x[k]), each linearly
// interpolated between the two samples. t and x must have the same length; t increasing.
std::vector<double> upward_crossing_times(const std::vector<double>& t,
                                          const std::vector<double>& x, double level = 0.0);

// Mean interval (s) between consecutive events at or after t_start; 0 if fewer than two.
double mean_period(const std::vector<double>& events,
                   double t_start = -std::numeric_limits<double>::infinity());

// Wraps a phase (cycles) into [0, 1).
double wrap_phase(double phase);

// Shortest signed distance a - b between two phases on the unit circle, in [-0.5, 0.5).
double phase_difference(double a, double b);

struct PhaseOffsetStatistics {
  double mean = 0.0;           // cycles in [0, 1), circular mean of the per-cycle offsets
  double max_deviation = 0.0;  // cycles, largest |offset - mean| on the circle
  int count = 0;               // number of per-cycle offsets used
};

// Phase of `events` relative to `reference_events`, in cycles: every event e at or after t_start
// that lies between two reference events r_k <= e < r_{k+1} gives (e - r_k) / (r_{k+1} - r_k);
// the result is the circular mean of those (count 0 and mean 0 when none qualifies).
// Example: reference = LH touch-downs, events = LF touch-downs gives LF's lag behind LH.
PhaseOffsetStatistics phase_offset(const std::vector<double>& reference_events,
                                   const std::vector<double>& events,
                                   double t_start = -std::numeric_limits<double>::infinity());

}  // namespace felis::neural
