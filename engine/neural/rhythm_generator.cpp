#include "engine/neural/rhythm_generator.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace felis::neural {

namespace {

double rectify(double x) { return x > 0.0 ? x : 0.0; }

// d/dt of one half-centre given the extra inputs to its flexor and extensor equations.
HalfCentreState half_centre_derivative(const HalfCentreState& s, const MatsuokaParams& p,
                                       double tau, double T, double input_flexor,
                                       double input_extensor) {
  const double y_f = rectify(s.x_flexor);
  const double y_e = rectify(s.x_extensor);
  HalfCentreState d;
  d.x_flexor = (p.c - s.x_flexor - p.b * s.v_flexor - p.a * y_e + input_flexor) / tau;
  d.x_extensor = (p.c - s.x_extensor - p.b * s.v_extensor - p.a * y_f + input_extensor) / tau;
  d.v_flexor = (y_f - s.v_flexor) / T;
  d.v_extensor = (y_e - s.v_extensor) / T;
  return d;
}

HalfCentreState axpy(const HalfCentreState& x, double h, const HalfCentreState& d) {
  return {x.x_flexor + h * d.x_flexor, x.x_extensor + h * d.x_extensor, x.v_flexor + h * d.v_flexor,
          x.v_extensor + h * d.v_extensor};
}

HalfCentreState rk4_combine(const HalfCentreState& x, double h, const HalfCentreState& k1,
                            const HalfCentreState& k2, const HalfCentreState& k3,
                            const HalfCentreState& k4) {
  const double w = h / 6.0;
  return {x.x_flexor + w * (k1.x_flexor + 2.0 * k2.x_flexor + 2.0 * k3.x_flexor + k4.x_flexor),
          x.x_extensor +
              w * (k1.x_extensor + 2.0 * k2.x_extensor + 2.0 * k3.x_extensor + k4.x_extensor),
          x.v_flexor + w * (k1.v_flexor + 2.0 * k2.v_flexor + 2.0 * k3.v_flexor + k4.v_flexor),
          x.v_extensor +
              w * (k1.v_extensor + 2.0 * k2.v_extensor + 2.0 * k3.v_extensor + k4.v_extensor)};
}

double half_centre_output(const HalfCentreState& s) {
  return rectify(s.x_flexor) - rectify(s.x_extensor);
}

// Fixed asymmetric start used to find the limit cycle (and as the start when it does not exist).
constexpr HalfCentreState kAsymmetricStart{0.1, 0.0, 0.0, 0.0};

}  // namespace

// One period of the free half-centre's limit cycle, sampled every sample_dt from its upward zero
// crossing of y_f - y_e; empty (period 0) when the neuron does not oscillate.
struct FreeLimitCycle {
  std::vector<HalfCentreState> samples;
  double period = 0.0;
  double sample_dt = 0.0;
};

namespace {

FreeLimitCycle compute_free_limit_cycle(const MatsuokaParams& neuron, double tau, double T,
                                        double extensor_bias) {
  // Integrate one free half-centre finely until transients have died, then record one period
  // between two upward zero crossings of y_f - y_e.
  const double h = tau / 100.0;
  const double settle_time = 60.0 * T;  // adaptation transients decay with time constant ~T
  const double record_limit = 40.0 * (T + tau);
  FreeLimitCycle cycle;
  cycle.sample_dt = h;
  if (!matsuoka_oscillates(neuron)) return cycle;  // no limit cycle: start at kAsymmetricStart
  HalfCentreState s = kAsymmetricStart;
  const double bias = extensor_bias * neuron.c;  // the asymmetric tonic drive
  const auto advance = [&](HalfCentreState& x) {
    const HalfCentreState k1 = half_centre_derivative(x, neuron, tau, T, -bias, bias);
    const HalfCentreState k2 =
        half_centre_derivative(axpy(x, 0.5 * h, k1), neuron, tau, T, -bias, bias);
    const HalfCentreState k3 =
        half_centre_derivative(axpy(x, 0.5 * h, k2), neuron, tau, T, -bias, bias);
    const HalfCentreState k4 = half_centre_derivative(axpy(x, h, k3), neuron, tau, T, -bias, bias);
    x = rk4_combine(x, h, k1, k2, k3, k4);
  };
  for (double t = 0.0; t < settle_time; t += h) advance(s);

  // Find the first upward zero crossing.
  double previous = half_centre_output(s);
  double t = 0.0;
  bool found = false;
  while (t < record_limit) {
    advance(s);
    t += h;
    const double now = half_centre_output(s);
    if (previous <= 0.0 && now > 0.0) {
      found = true;
      break;
    }
    previous = now;
  }
  if (!found) return cycle;  // no oscillation: period stays 0
  cycle.samples.push_back(s);
  previous = half_centre_output(s);
  t = 0.0;
  while (t < record_limit) {
    advance(s);
    t += h;
    const double now = half_centre_output(s);
    if (previous <= 0.0 && now > 0.0) {
      cycle.period = t;
      return cycle;
    }
    cycle.samples.push_back(s);
    previous = now;
  }
  cycle.samples.clear();  // did not close a cycle: treat as not oscillating
  return cycle;
}

// The limit cycle depends only on the neuron and the scaled time constants, and every episode of
// a scenario (an optimiser runs thousands) builds the same network: it is computed once per
// process and shared. The cache is small (a few periods are used at a time) and thread-safe; the
// values are the same whichever thread computes them.
std::shared_ptr<const FreeLimitCycle> shared_free_limit_cycle(const MatsuokaParams& n, double tau,
                                                              double T, double extensor_bias) {
  using Key = std::array<double, 8>;
  static std::mutex mutex;
  static std::vector<std::pair<Key, std::shared_ptr<const FreeLimitCycle>>> cache;
  constexpr std::size_t kMaxEntries = 16;
  const Key key{n.tau, n.T, n.a, n.b, n.c, tau, T, extensor_bias};
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& entry : cache)
      if (entry.first == key) return entry.second;
  }
  auto cycle =
      std::make_shared<const FreeLimitCycle>(compute_free_limit_cycle(n, tau, T, extensor_bias));
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= kMaxEntries) cache.erase(cache.begin());
  cache.emplace_back(key, cycle);
  return cycle;
}

}  // namespace

RhythmGenerator::RhythmGenerator(const RhythmNetworkSpec& spec) : spec_(spec) {
  if (!(spec_.time_scale > 0.0)) throw std::invalid_argument("RhythmGenerator: time_scale <= 0");
  if (!(spec_.neuron.tau > 0.0) || !(spec_.neuron.T > 0.0))
    throw std::invalid_argument("RhythmGenerator: tau and T must be > 0");
  if (!(std::abs(spec_.extensor_bias) < 1.0))
    throw std::invalid_argument("RhythmGenerator: |extensor_bias| must be < 1");
  tau_ = spec_.neuron.tau / spec_.time_scale;
  T_ = spec_.neuron.T / spec_.time_scale;
  free_cycle_ = shared_free_limit_cycle(spec_.neuron, tau_, T_, spec_.extensor_bias);
  free_period_ = free_cycle_->period;
  cycle_sample_dt_ = free_cycle_->sample_dt;
  reset();
}

HalfCentreState RhythmGenerator::free_limit_cycle_state(double phase) const {
  const std::vector<HalfCentreState>& samples = free_cycle_->samples;
  if (samples.empty()) return kAsymmetricStart;
  const double wrapped = phase - std::floor(phase);
  const auto index =
      static_cast<std::size_t>(std::lround(wrapped * free_period_ / cycle_sample_dt_));
  return samples[std::min(index, samples.size() - 1)];
}

void RhythmGenerator::reset() {
  time_ = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // A leg lagging by phi is at phase 1 - phi of its cycle when the phase origin passes.
    state_[leg] = free_limit_cycle_state(1.0 - spec_.initial_phase_lag[leg]);
  }
}

RhythmGenerator::NetworkState RhythmGenerator::derivative(
    const NetworkState& s, const std::array<double, kNumLegs>& g) const {
  std::array<double, kNumLegs> y_f{};
  std::array<double, kNumLegs> y_e{};
  for (int j = 0; j < kNumLegs; ++j) {
    y_f[j] = rectify(s[j].x_flexor);
    y_e[j] = rectify(s[j].x_extensor);
  }
  NetworkState d{};
  const double bias = spec_.extensor_bias * spec_.neuron.c;  // the asymmetric tonic drive
  for (int i = 0; i < kNumLegs; ++i) {
    double input_flexor = -spec_.feedback_gain * g[i] - bias;
    double input_extensor = spec_.feedback_gain * g[i] + bias;
    for (int j = 0; j < kNumLegs; ++j) {
      if (j == i) continue;
      const double w = spec_.same_type_coupling[i][j];
      const double c = spec_.cross_type_coupling[i][j];
      input_flexor += w * y_f[j] + c * y_e[j];
      input_extensor += w * y_e[j] + c * y_f[j];
    }
    d[i] = half_centre_derivative(s[i], spec_.neuron, tau_, T_, input_flexor, input_extensor);
  }
  return d;
}

void RhythmGenerator::rk4_step(double h, const std::array<double, kNumLegs>& g) {
  const NetworkState k1 = derivative(state_, g);
  NetworkState tmp{};
  for (int i = 0; i < kNumLegs; ++i) tmp[i] = axpy(state_[i], 0.5 * h, k1[i]);
  const NetworkState k2 = derivative(tmp, g);
  for (int i = 0; i < kNumLegs; ++i) tmp[i] = axpy(state_[i], 0.5 * h, k2[i]);
  const NetworkState k3 = derivative(tmp, g);
  for (int i = 0; i < kNumLegs; ++i) tmp[i] = axpy(state_[i], h, k3[i]);
  const NetworkState k4 = derivative(tmp, g);
  for (int i = 0; i < kNumLegs; ++i)
    state_[i] = rk4_combine(state_[i], h, k1[i], k2[i], k3[i], k4[i]);
}

void RhythmGenerator::step(double dt, const std::array<double, kNumLegs>& foot_contact) {
  if (!(dt > 0.0)) return;
  std::array<double, kNumLegs> g{};
  for (int i = 0; i < kNumLegs; ++i) g[i] = std::clamp(foot_contact[i], 0.0, 1.0);
  const double max_substep = 0.2 * tau_;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / max_substep - 1e-9)));
  const double h = dt / substeps;
  for (int k = 0; k < substeps; ++k) rk4_step(h, g);
  time_ += dt;
}

void RhythmGenerator::step(double dt) { step(dt, {0.0, 0.0, 0.0, 0.0}); }

double RhythmGenerator::output(int leg) const { return half_centre_output(state_[leg]); }
double RhythmGenerator::flexor(int leg) const { return rectify(state_[leg].x_flexor); }
double RhythmGenerator::extensor(int leg) const { return rectify(state_[leg].x_extensor); }

std::array<double, kNumLegs> RhythmGenerator::outputs() const {
  std::array<double, kNumLegs> out{};
  for (int i = 0; i < kNumLegs; ++i) out[i] = output(i);
  return out;
}

}  // namespace felis::neural
