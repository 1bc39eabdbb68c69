#include "engine/sim/gait_measures.hpp"

#include <algorithm>
#include <cmath>

#include "engine/neural/phase_analysis.hpp"

namespace felis::sim {

SwingMeasures swing_measures(const std::vector<double>& time,
                             const std::array<std::vector<double>, 4>& stance,
                             const std::array<std::vector<double>, 4>& toe_height,
                             double min_swing) {
  SwingMeasures m;
  for (int leg = 0; leg < 4; ++leg) {
    const std::vector<double>& st = stance[leg];
    const std::vector<double>& z = toe_height[leg];
    double duration_sum = 0.0, clearance_sum = 0.0;
    int swings = 0;
    bool in_swing = false;
    double lift_off = 0.0, highest = 0.0;
    for (std::size_t i = 1; i < time.size(); ++i) {
      if (st[i - 1] >= 0.5 && st[i] < 0.5) {
        in_swing = true;
        lift_off = time[i];
        highest = z[i];
      } else if (in_swing) {
        highest = std::max(highest, z[i]);
        if (st[i] >= 0.5) {  // touch-down: the swing ends here
          in_swing = false;
          const double duration = time[i] - lift_off;
          if (lasts_at_least(duration, min_swing)) {
            duration_sum += duration;
            clearance_sum += highest - z[i];
            ++swings;
          } else {
            ++m.short_liftoffs[leg];
          }
        }
      }
    }
    if (swings > 0) {
      m.swing_duration[leg] = duration_sum / swings;
      m.foot_clearance[leg] = clearance_sum / swings;
    }
  }
  return m;
}

double phase_error_max(const GaitMetrics& measured, const std::array<double, 4>& target) {
  if (measured.strides == 0) return 0.5;
  double worst = 0.0;
  for (int leg : {0, 1, 3})  // LF, RF, RH; LH is the reference
    worst = std::max(worst,
                     std::abs(neural::phase_difference(measured.phase_offset[leg], target[leg])));
  return worst;
}

double cost_of_transport(const std::vector<double>& effort, double interval,
                         const std::vector<double>& torso_x, double mass, double gravity,
                         double min_distance) {
  if (effort.empty() || torso_x.empty()) return 0.0;
  double sum = 0.0;
  for (double e : effort) sum += e * interval;
  const double distance = std::max(torso_x.back() - torso_x.front(), min_distance);
  return sum / (mass * gravity * distance);
}

namespace {

// Root mean square of (series[k] - about); 0 for an empty series.
double rms_about(const std::vector<double>& series, double about) {
  if (series.empty()) return 0.0;
  double sq = 0.0;
  for (double x : series) sq += (x - about) * (x - about);
  return std::sqrt(sq / series.size());
}

}  // namespace

double speed_fluctuation(const std::vector<double>& forward_speed, double mean) {
  return rms_about(forward_speed, mean);
}

double pitch_fluctuation(const std::vector<double>& pitch) {
  if (pitch.empty()) return 0.0;
  double sum = 0.0;
  for (double p : pitch) sum += p;
  return rms_about(pitch, sum / pitch.size());
}

double forward_window_fraction(const std::vector<double>& time,
                               const std::vector<double>& forward_speed, double window) {
  if (time.size() < 2 || !(window > 0.0)) return 0.0;
  // A small slack so that a sample on a window boundary (up to round-off) starts the next window.
  constexpr double kSlack = 1e-9;
  const double t0 = time.front();
  const auto whole = static_cast<long>(std::floor((time.back() - t0) / window + kSlack));
  if (whole <= 0) return 0.0;
  std::vector<double> sum(whole, 0.0);
  std::vector<int> count(whole, 0);
  for (std::size_t k = 0; k < time.size(); ++k) {
    const auto w = static_cast<long>(std::floor((time[k] - t0) / window + kSlack));
    if (w >= whole) break;
    sum[w] += forward_speed[k];
    ++count[w];
  }
  int windows = 0, forward = 0;
  for (long w = 0; w < whole; ++w) {
    if (count[w] == 0) continue;
    ++windows;
    if (sum[w] / count[w] > 0.0) ++forward;
  }
  return windows ? static_cast<double>(forward) / windows : 0.0;
}

}  // namespace felis::sim
