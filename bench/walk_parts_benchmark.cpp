// The walking cat (configs/walk.yaml) taken apart, as `felis bench` reports it: one untimed full
// run records every part's inputs (scenarios/bench_parts.hpp), then each case replays one part
// over those 5000 steps. items_per_second is physics steps per CPU second; time per iteration is
// one 5 s run of that part.
//
//   BM_WalkFull          controller + muscles + physics (felis bench full_steps_per_s)
//   BM_WalkReplay        the physics of the same motion, no controller (replay_steps_per_s)
//   BM_WalkController    the whole controller on the recorded sensors, no physics
//   BM_WalkMuscles       the 20 MTUs on the recorded stimulations and joint angles
//   BM_WalkRhythm        the rhythm generator on the recorded foot contacts
//   BM_WalkPattern       pattern formation on the recorded RG outputs
//   BM_WalkReflexLayer   stance detection, swing gates, delay lines and reflex laws
//   BM_WalkEpisode       one whole 5 s episode as an optimiser evaluates it (items = episodes)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "engine/body/cat_body.hpp"
#include "engine/sim/episode.hpp"
#include "scenarios/bench_parts.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::bench {
namespace {

constexpr long kSteps = 5000;  // 5 s at dt = 1 ms, as `felis bench`

const scenarios::ScenarioSpec& walk() {
  static const scenarios::ScenarioSpec spec =
      scenarios::load_scenario(std::filesystem::path(FELIS_SOURCE_DIR) / "configs/walk.yaml");
  return spec;
}

const scenarios::StepRecording& walk_recording() {
  static const scenarios::StepRecording r = scenarios::record_full_run(walk(), kSteps);
  return r;
}

template <double (*Part)(const scenarios::ScenarioSpec&, const scenarios::StepRecording&)>
void run_part(benchmark::State& state) {
  const scenarios::StepRecording& r = walk_recording();
  for (auto _ : state) benchmark::DoNotOptimize(Part(walk(), r));
  state.SetItemsProcessed(state.iterations() * r.steps());
}

double full_run(const scenarios::ScenarioSpec& spec, const scenarios::StepRecording& r) {
  body::CatBody cat(spec.episode.model, spec.episode.world);
  std::unique_ptr<sim::Controller> controller = scenarios::make_controller(spec);
  controller->reset(cat.sensors());
  sim::JointTorques torques{};
  for (long i = 0; i < r.steps(); ++i) {
    controller->update(cat.sensors(), spec.episode.world.timestep, torques);
    cat.set_joint_torques(torques);
    cat.step();
  }
  return cat.sensors().torso_position[0];
}

void BM_WalkFull(benchmark::State& s) { run_part<full_run>(s); }
void BM_WalkReplay(benchmark::State& s) { run_part<scenarios::replay_physics>(s); }
void BM_WalkController(benchmark::State& s) { run_part<scenarios::run_controller_alone>(s); }
void BM_WalkMuscles(benchmark::State& s) { run_part<scenarios::run_muscles>(s); }
void BM_WalkRhythm(benchmark::State& s) { run_part<scenarios::run_rhythm_generator>(s); }
void BM_WalkPattern(benchmark::State& s) { run_part<scenarios::run_pattern_formation>(s); }
void BM_WalkReflexLayer(benchmark::State& s) { run_part<scenarios::run_reflex_layer>(s); }

void BM_WalkEpisode(benchmark::State& state) {
  sim::EpisodeSpec episode = walk().episode;
  episode.duration = 5.0;
  for (auto _ : state) {
    std::unique_ptr<sim::Controller> controller = scenarios::make_controller(walk());
    benchmark::DoNotOptimize(sim::run_episode(episode, *controller).summary.distance);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_WalkFull)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_WalkReplay)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_WalkController)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_WalkMuscles)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_WalkRhythm)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_WalkPattern)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_WalkReflexLayer)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_WalkEpisode)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace felis::bench
