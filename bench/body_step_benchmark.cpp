// Timings of one physics step of the cat (configs/models/cat.yaml, dt 1 ms, 10 solver iterations),
// in the same setting as `felis bench`: each benchmark iteration is one fresh body run for
// kStepsPerRun steps, and items_per_second is physics steps per second of process CPU time
// (Google Benchmark's default; `felis bench` divides by wall time, which a loaded machine
// inflates).
//
//   BM_BareStep      the passive cat (zero actuator torques) dropped on the ground: what
//                    `felis bench` reports as bare_steps_per_s. It collapses and comes to rest
//                    lying, with 3-11 contact points depending on how it lands (see
//                    docs/performance.md: the figure depends on the resting pose).
//   BM_PostureStep   the posture harness (joint PD) holding the cat standing on its four feet: a
//                    steady 4-contact load, the stable figure to compare changes with.
//   BM_FreeFallStep  the cat falling far above the ground: the cost of a step without contacts.
//
// Counter final_foot_load_N: the summed foot force at the end of a run, which tells the regime that
// ran (about m g = 39.2 N standing on four feet, ~0 N lying on the torso or falling).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "engine/body/cat_body.hpp"
#include "engine/sim/controller.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::bench {
namespace {

constexpr long kStepsPerRun = 5000;  // 5 s at dt = 1 ms, as `felis bench`

const scenarios::ScenarioSpec& stand_scenario() {
  static const scenarios::ScenarioSpec spec =
      scenarios::load_scenario(std::filesystem::path(FELIS_SOURCE_DIR) / "configs/stand.yaml");
  return spec;
}

// One fresh body per iteration, stepped kStepsPerRun times, passive or driven by the scenario's
// controller (the posture harness).
void run_episodes(benchmark::State& state, const body::WorldSpec& world, bool with_controller) {
  const scenarios::ScenarioSpec& spec = stand_scenario();
  double foot_load = 0.0;
  for (auto _ : state) {
    body::CatBody cat(spec.episode.model, world);
    std::unique_ptr<sim::Controller> controller;
    if (with_controller) {
      controller = scenarios::make_controller(spec);
      controller->reset(cat.sensors());
    }
    sim::JointTorques torques{};
    for (long i = 0; i < kStepsPerRun; ++i) {
      if (controller) {
        controller->update(cat.sensors(), world.timestep, torques);
        cat.set_joint_torques(torques);
      }
      cat.step();
    }
    for (double f : cat.sensors().foot_force) foot_load += f;
    benchmark::DoNotOptimize(cat.sensors().torso_position);
  }
  state.SetItemsProcessed(state.iterations() * kStepsPerRun);
  state.counters["final_foot_load_N"] =
      benchmark::Counter(foot_load / static_cast<double>(state.iterations()));
}

void BM_BareStep(benchmark::State& state) {
  run_episodes(state, stand_scenario().episode.world, /*with_controller=*/false);
}

void BM_PostureStep(benchmark::State& state) {
  run_episodes(state, stand_scenario().episode.world, /*with_controller=*/true);
}

void BM_FreeFallStep(benchmark::State& state) {
  body::WorldSpec world = stand_scenario().episode.world;
  world.drop_height = 200.0;  // m: 5 s of fall (123 m) never reaches the ground
  run_episodes(state, world, /*with_controller=*/false);
}

BENCHMARK(BM_BareStep)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_PostureStep)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_FreeFallStep)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace felis::bench
