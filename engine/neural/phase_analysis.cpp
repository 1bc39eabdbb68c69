#include "engine/neural/phase_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace felis::neural {

namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
}  // namespace

std::vector<double> upward_crossing_times(const std::vector<double>& t,
                                          const std::vector<double>& x, double level) {
  if (t.size() != x.size()) throw std::invalid_argument("upward_crossing_times: size mismatch");
  std::vector<double> crossings;
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (x[k - 1] < level && x[k] >= level) {
      const double fraction = (level - x[k - 1]) / (x[k] - x[k - 1]);
      crossings.push_back(t[k - 1] + fraction * (t[k] - t[k - 1]));
    }
  }
  return crossings;
}

double mean_period(const std::vector<double>& events, double t_start) {
  const auto first = std::lower_bound(events.begin(), events.end(), t_start);
  const auto count = std::distance(first, events.end());
  if (count < 2) return 0.0;
  return (events.back() - *first) / static_cast<double>(count - 1);
}

double wrap_phase(double phase) {
  const double wrapped = phase - std::floor(phase);
  return wrapped >= 1.0 ? 0.0 : wrapped;
}

double phase_difference(double a, double b) { return wrap_phase(a - b + 0.5) - 0.5; }

PhaseOffsetStatistics phase_offset(const std::vector<double>& reference_events,
                                   const std::vector<double>& events, double t_start) {
  std::vector<double> offsets;
  for (const double e : events) {
    if (e < t_start) continue;
    // r_k <= e < r_{k+1}
    const auto next = std::upper_bound(reference_events.begin(), reference_events.end(), e);
    if (next == reference_events.begin() || next == reference_events.end()) continue;
    const double r0 = *(next - 1);
    const double r1 = *next;
    offsets.push_back((e - r0) / (r1 - r0));
  }
  PhaseOffsetStatistics stats;
  stats.count = static_cast<int>(offsets.size());
  if (offsets.empty()) return stats;
  double sum_cos = 0.0;
  double sum_sin = 0.0;
  for (const double o : offsets) {
    sum_cos += std::cos(kTwoPi * o);
    sum_sin += std::sin(kTwoPi * o);
  }
  stats.mean = wrap_phase(std::atan2(sum_sin, sum_cos) / kTwoPi);
  for (const double o : offsets)
    stats.max_deviation = std::max(stats.max_deviation, std::fabs(phase_difference(o, stats.mean)));
  return stats;
}

}  // namespace felis::neural
