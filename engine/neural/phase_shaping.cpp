#include "engine/neural/phase_shaping.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/neural/phase_analysis.hpp"
#include "engine/neural/rhythm_generator.hpp"

namespace felis::neural {

double settled_extensor_fraction(const RhythmNetworkSpec& spec, double settle_time,
                                 double measure_time) {
  RhythmGenerator rg(spec);
  const double dt = 0.001;
  std::vector<double> t, y, minus_y;
  const auto steps = static_cast<long>((settle_time + measure_time) / dt);
  for (long k = 0; k < steps; ++k) {
    rg.step(dt);
    if (rg.time() >= settle_time) {
      t.push_back(rg.time());
      y.push_back(rg.output(kLegLH));
      minus_y.push_back(-rg.output(kLegLH));
    }
  }
  const std::vector<double> swing_starts = upward_crossing_times(t, y);
  const std::vector<double> stance_starts = upward_crossing_times(t, minus_y);
  // Per cycle [swing start k, swing start k + 1): the extensor phase runs from the stance start in
  // between to the cycle's end.
  double sum = 0.0;
  int cycles = 0;
  std::size_t s = 0;
  for (std::size_t k = 0; k + 1 < swing_starts.size(); ++k) {
    while (s < stance_starts.size() && stance_starts[s] <= swing_starts[k]) ++s;
    if (s == stance_starts.size() || stance_starts[s] >= swing_starts[k + 1]) continue;
    sum += (swing_starts[k + 1] - stance_starts[s]) / (swing_starts[k + 1] - swing_starts[k]);
    ++cycles;
  }
  return cycles > 0 ? sum / cycles : 0.0;
}

double extensor_bias_for_fraction(const RhythmNetworkSpec& spec, double fraction,
                                  double tolerance) {
  if (!(fraction > 0.0 && fraction < 1.0))
    throw std::invalid_argument("extensor_bias_for_fraction: fraction must lie in (0, 1)");
  RhythmNetworkSpec trial = spec;
  if (std::abs(fraction - 0.5) <= tolerance) return 0.0;  // the symmetric half-centre
  // Bisection on |beta| in [0, kMaxBias], towards the side of the asked fraction: `near` keeps a
  // bias whose fraction falls short, `far` one that overshoots or stops the oscillation.
  constexpr double kMaxBias = 0.95;
  const double sign = fraction > 0.5 ? 1.0 : -1.0;
  double near = 0.0, far = kMaxBias;
  double short_of = 0.5, beyond = 1.0;  // the nearest fractions reached on either side
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double mid = 0.5 * (near + far);
    trial.extensor_bias = sign * mid;
    const double f = settled_extensor_fraction(trial);
    if (f > 0.0 && std::abs(f - fraction) <= tolerance) return trial.extensor_bias;
    const bool overshoots = f <= 0.0 || sign * (f - fraction) > 0.0;
    (overshoots ? far : near) = mid;
    if (f > 0.0 && !overshoots) short_of = f;
    if (f > 0.0 && overshoots) beyond = f;
  }
  // Near the bias where the oscillation stops the fraction jumps: there is no bias in between.
  throw std::runtime_error(
      "no extensor bias gives an extensor-phase fraction of " + std::to_string(fraction) +
      " while the RG oscillates (it reaches " + std::to_string(short_of) + ", then " +
      (beyond < 1.0 ? std::to_string(beyond) : std::string("no oscillation")) + ")");
}

}  // namespace felis::neural
