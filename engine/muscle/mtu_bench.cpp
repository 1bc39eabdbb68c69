// Cost of the muscles per physics step: a 20-muscle set (test_muscle_set.hpp: the layout's
// muscles with round numbers; the cat's own set is timed on a recorded walk by BM_WalkMuscles in
// bench/) stepped at dt = 1 ms under a walking-like pattern (moving joints, alternating
// stimulation). Reported as ns per muscle-step.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "engine/muscle/mtu.hpp"
#include "engine/muscle/test_muscle_set.hpp"

namespace felis::muscle {
namespace {

void BM_MuscleSetStep(benchmark::State& state) {
  MuscleSet set(testing::test_muscle_set());
  const auto q_ref = testing::test_reference_posture();
  set.init(q_ref.data(), 0.05);
  // Inputs of a 1 s "gait cycle" precomputed, so that only the muscles are timed.
  constexpr int kCycle = 1000;
  std::vector<std::array<double, kNumJoints>> q(kCycle);
  std::vector<std::array<double, kNumMuscles>> stim(kCycle);
  for (int k = 0; k < kCycle; ++k) {
    const double phase = 2.0 * 3.14159265358979 * k / kCycle;
    for (int j = 0; j < kNumJoints; ++j) q[k][j] = q_ref[j] + 0.4 * std::sin(phase + j);
    for (int i = 0; i < kNumMuscles; ++i) stim[k][i] = std::sin(phase + i) > 0.3 ? 0.6 : 0.02;
  }
  double tau[kNumJoints];
  long k = 0;
  for (auto _ : state) {
    const int c = static_cast<int>(k++ % kCycle);
    for (double& x : tau) x = 0.0;
    set.step(0.001, stim[c].data(), q[c].data(), tau);
    benchmark::DoNotOptimize(tau);
  }
  state.counters["s_per_muscle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kNumMuscles,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MuscleSetStep);

void BM_SingleMtuStep(benchmark::State& state) {
  MuscleParams p;
  p.f_max = 100.0;
  p.l_opt = 0.03;
  p.l_slack = 0.05;
  p.v_max = 10.0;
  const double stim_level = state.range(0) / 100.0;
  MuscleState s = equilibrium_state(p, 0.08, stim_level);
  long k = 0;
  for (auto _ : state) {
    const double l_mtu = 0.08 + 0.005 * std::sin(0.00628 * (k++ % 1000));
    step_mtu(p, 0.001, stim_level, l_mtu, s);
    benchmark::DoNotOptimize(s);
  }
  state.counters["s_per_muscle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SingleMtuStep)->Arg(1)->Arg(30)->Arg(100);

}  // namespace
}  // namespace felis::muscle

BENCHMARK_MAIN();
