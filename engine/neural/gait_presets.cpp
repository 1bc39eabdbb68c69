#include "engine/neural/gait_presets.hpp"

#include <stdexcept>
#include <vector>

#include "engine/neural/phase_analysis.hpp"
#include "engine/neural/rhythm_generator.hpp"

namespace felis::neural {

const char* gait_name(GaitPattern gait) {
  switch (gait) {
    case GaitPattern::walk:
      return "walk";
    case GaitPattern::trot:
      return "trot";
    case GaitPattern::pace:
      return "pace";
    case GaitPattern::bound:
      return "bound";
  }
  return "unknown";
}

std::optional<GaitPattern> gait_from_name(const std::string& name) {
  for (const GaitPattern g :
       {GaitPattern::walk, GaitPattern::trot, GaitPattern::pace, GaitPattern::bound}) {
    if (name == gait_name(g)) return g;
  }
  return std::nullopt;
}

std::array<double, kNumLegs> gait_phase_lags(GaitPattern gait) {
  //        LF    RF    LH   RH
  switch (gait) {
    case GaitPattern::walk:
      return {0.25, 0.75, 0.0, 0.5};
    case GaitPattern::trot:
      return {0.5, 0.0, 0.0, 0.5};
    case GaitPattern::pace:
      return {0.0, 0.5, 0.0, 0.5};
    case GaitPattern::bound:
      return {0.5, 0.5, 0.0, 0.0};
  }
  return {0.0, 0.0, 0.0, 0.0};
}

LegCouplingMatrix gait_coupling(GaitPattern gait, double gain) {
  LegCouplingMatrix w{};
  if (gait == GaitPattern::walk) {
    for (int i = 0; i < kNumLegs; ++i)
      for (int j = 0; j < kNumLegs; ++j)
        if (i != j) w[i][j] = -gain;
    // Directed ring LH -> LF -> RH -> RF -> LH: w[successor][predecessor] = +gain.
    w[kLegLF][kLegLH] = gain;
    w[kLegRH][kLegLF] = gain;
    w[kLegRF][kLegRH] = gain;
    w[kLegLH][kLegRF] = gain;
    return w;
  }
  // In phase (+gain) or anti-phase (-gain) by the target lags, which are all 0 or 0.5 here.
  const std::array<double, kNumLegs> lags = gait_phase_lags(gait);
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < kNumLegs; ++j)
      if (i != j) w[i][j] = (lags[i] == lags[j]) ? gain : -gain;
  return w;
}

RhythmNetworkSpec gait_network_spec(GaitPattern gait, const MatsuokaParams& neuron,
                                    double time_scale, double gain, double feedback_gain) {
  RhythmNetworkSpec spec;
  spec.neuron = neuron;
  spec.time_scale = time_scale;
  spec.same_type_coupling = gait_coupling(gait, gain);
  spec.feedback_gain = feedback_gain;
  spec.initial_phase_lag = gait_phase_lags(gait);
  return spec;
}

double settled_network_period(const RhythmNetworkSpec& spec, double settle_time,
                              double measure_time) {
  RhythmGenerator rg(spec);
  const double dt = 0.001;
  std::vector<double> t;
  std::vector<double> y;
  const auto steps = static_cast<long>((settle_time + measure_time) / dt);
  for (long k = 0; k < steps; ++k) {
    rg.step(dt);
    if (rg.time() >= settle_time) {
      t.push_back(rg.time());
      y.push_back(rg.output(kLegLH));
    }
  }
  return mean_period(upward_crossing_times(t, y));
}

double time_scale_for_period(const RhythmNetworkSpec& spec, double target_period) {
  if (!(target_period > 0.0)) throw std::invalid_argument("time_scale_for_period: period <= 0");
  const double period = settled_network_period(spec);
  if (period <= 0.0) throw std::runtime_error("time_scale_for_period: network does not oscillate");
  return spec.time_scale * period / target_period;
}

}  // namespace felis::neural
