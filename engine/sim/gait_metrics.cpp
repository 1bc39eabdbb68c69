#include "engine/sim/gait_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/neural/phase_analysis.hpp"

namespace felis::sim {
namespace {

constexpr int kReferenceLeg = 2;  // LH

std::vector<double> touchdowns(const std::vector<double>& time, const std::vector<double>& stance,
                               double from, double min_swing) {
  std::vector<double> out;
  double lift_off = -std::numeric_limits<double>::infinity();  // latest stance -> swing
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (stance[i - 1] >= 0.5 && stance[i] < 0.5) lift_off = time[i];
    const bool touch_down = stance[i - 1] < 0.5 && stance[i] >= 0.5;
    if (touch_down && time[i] >= from && lasts_at_least(time[i] - lift_off, min_swing))
      out.push_back(time[i]);
  }
  return out;
}

}  // namespace

GaitMetrics gait_metrics(const std::vector<double>& time,
                         const std::array<std::vector<double>, 4>& stance, double from,
                         double min_swing) {
  GaitMetrics m;
  for (int leg = 0; leg < 4; ++leg) {
    double in_stance = 0.0;
    int samples = 0;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (time[i] >= from) {
        in_stance += stance[leg][i] >= 0.5 ? 1.0 : 0.0;
        ++samples;
      }
    m.duty_factor[leg] = samples ? in_stance / samples : 0.0;
  }
  const std::vector<double> reference = touchdowns(time, stance[kReferenceLeg], from, min_swing);
  if (reference.size() < 2) return m;
  std::vector<double> periods;
  for (std::size_t i = 1; i < reference.size(); ++i)
    periods.push_back(reference[i] - reference[i - 1]);
  m.strides = static_cast<int>(periods.size());
  std::vector<double> sorted = periods;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  m.stride_frequency = 1.0 / sorted[sorted.size() / 2];

  for (int leg = 0; leg < 4; ++leg) {
    if (leg == kReferenceLeg) continue;
    const std::vector<double> own = touchdowns(time, stance[leg], from, min_swing);
    double sum_cos = 0.0, sum_sin = 0.0;
    for (std::size_t s = 0; s < periods.size(); ++s) {
      const double start = reference[s], period = periods[s];
      auto it = std::lower_bound(own.begin(), own.end(), start);
      if (it == own.end() || *it >= start + period) continue;
      const double phase = (*it - start) / period;
      sum_cos += std::cos(2 * M_PI * phase);
      sum_sin += std::sin(2 * M_PI * phase);
    }
    if (sum_cos == 0.0 && sum_sin == 0.0) continue;
    double mean = std::atan2(sum_sin, sum_cos) / (2 * M_PI);
    if (mean < 0.0) mean += 1.0;
    m.phase_offset[leg] = mean >= 1.0 ? 0.0 : mean;
  }
  return m;
}

double footfall_phase_error(const GaitMetrics& measured, const std::array<double, 4>& target) {
  if (measured.strides == 0) return 1.5;
  double error = 0.0;
  for (int leg : {0, 1, 3})  // LF, RF, RH; LH is the reference
    error += std::abs(neural::phase_difference(measured.phase_offset[leg], target[leg]));
  return error;
}

}  // namespace felis::sim
