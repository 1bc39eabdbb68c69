#include "scenarios/bench_command.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <vector>

#include "engine/body/cat_body.hpp"
#include "engine/sim/episode.hpp"
#include "scenarios/bench_parts.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

volatile double g_sink = 0.0;  // keeps every timed result alive

// CPU seconds of this thread: on a shared machine it leaves out the time the thread waits for a
// core, which wall time would add to whichever run happened to be descheduled.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <class Fn>
double seconds_of(Fn&& run_once) {
  const double start = thread_cpu_seconds();
  g_sink = g_sink + run_once();
  return thread_cpu_seconds() - start;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median CPU seconds of `repeats` calls of run_once().
template <class Fn>
double median_seconds(int repeats, Fn&& run_once) {
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) seconds.push_back(seconds_of(run_once));
  return median(seconds);
}

std::string fixed(double v, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace

std::string run_bench(const BenchOptions& options) {
  const ScenarioSpec spec = load_scenario(options.scenario);
  const body::WorldSpec& world = spec.episode.world;
  const int repeats = std::max(1, options.repeats);
  const long steps = std::max(1L, options.steps);
  const auto rate = [steps](double seconds) { return steps / seconds; };
  const auto ns_per_step = [steps](double seconds) { return 1e9 * seconds / steps; };

  // Bare physics: the cat on the ground with zero actuator torques (passive forces only); it
  // collapses and lies, so its contacts differ from a standing or walking cat's.
  const double bare = median_seconds(repeats, [&] {
    body::CatBody cat(spec.episode.model, world);
    for (long i = 0; i < steps; ++i) cat.step();
    return cat.sensors().torso_position[0];
  });
  // Full step: the scenario's controller computing torques every step (nothing recorded).
  const auto full_run = [&] {
    body::CatBody cat(spec.episode.model, world);
    std::unique_ptr<sim::Controller> controller = make_controller(spec);
    controller->reset(cat.sensors());
    sim::JointTorques torques{};
    for (long i = 0; i < steps; ++i) {
      controller->update(cat.sensors(), world.timestep, torques);
      cat.set_joint_torques(torques);
      cat.step();
    }
    return cat.sensors().torso_position[0];
  };
  // One untimed full run records every part's inputs. The runs are deterministic, so the replay
  // is the physics of exactly the full run's motion (same contacts) without the controller, and
  // each part replayed alone does exactly the work it did in the full run.
  const StepRecording recording = record_full_run(spec, steps);
  // Full and replay alternate, and the ratio is the median of the rounds' ratios, so that a change
  // of load on the machine hits both sides of a ratio alike.
  std::vector<double> full_times, replay_times, ratios;
  for (int r = 0; r < repeats; ++r) {
    full_times.push_back(seconds_of(full_run));
    replay_times.push_back(seconds_of([&] { return replay_physics(spec, recording); }));
    ratios.push_back(replay_times.back() / full_times.back());
  }
  const double full = median(full_times);
  const double replay = median(replay_times);
  const double full_over_replay = median(ratios);
  const double alone =
      median_seconds(repeats, [&] { return run_controller_alone(spec, recording); });
  const bool muscle_driven = !recording.stimulations.empty();
  const bool reflex = !recording.reflex_inputs.empty();
  double muscles = 0.0, rg = 0.0, pf = 0.0, laws = 0.0;
  if (muscle_driven)
    muscles = median_seconds(repeats, [&] { return run_muscles(spec, recording); });
  if (reflex) {
    rg = median_seconds(repeats, [&] { return run_rhythm_generator(spec, recording); });
    pf = median_seconds(repeats, [&] { return run_pattern_formation(spec, recording); });
    laws = median_seconds(repeats, [&] { return run_reflex_layer(spec, recording); });
  }
  // Whole episodes as an optimiser evaluates them: controller built, 5 s run and recorded.
  sim::EpisodeSpec episode = spec.episode;
  episode.duration = 5.0;
  const double episode_seconds = median_seconds(repeats, [&] {
    std::unique_ptr<sim::Controller> controller = make_controller(spec);
    return sim::run_episode(episode, *controller).summary.distance;
  });

  std::string y;
  y += "scenario: " + spec.file.string() + "\n";
  y += "controller: " + spec.controller.type + "\n";
  y += "timestep: " + std::to_string(world.timestep) + "\n";
  y += "solver_iterations: " + std::to_string(world.solver_iterations) + "\n";
  y += "steps_per_run: " + std::to_string(steps) + "\n";
  y += "runs: " + std::to_string(repeats) + "  # medians, one core, thread CPU time\n";
  y += "bare_steps_per_s: " + fixed(rate(bare), 0) + "\n";
  y += "replay_steps_per_s: " + fixed(rate(replay), 0) +
       "  # physics of the full run's motion, no controller\n";
  y += "full_steps_per_s: " + fixed(rate(full), 0) + "  # controller + muscles + physics\n";
  y += "full_over_bare: " + fixed(bare / full, 3) +
       "  # bare lies collapsed (other contacts): compare full_over_replay\n";
  y += "full_over_replay: " + fixed(full_over_replay, 3) + "  # median of the rounds' ratios\n";
  y += "realtime_factor: " + fixed(rate(bare) * world.timestep, 1) +
       "  # bare simulated seconds per wall second\n";
  y += "episodes_per_s: " + fixed(1.0 / episode_seconds, 2) +
       "  # 5 s episodes: controller built, run, recorded (as an optimiser evaluation)\n";
  y += "controller_ns_per_step:\n";
  y += "  in_full_run: " + fixed(ns_per_step(full - replay), 0) +
       "  # full minus replay step time\n";
  y += "  alone: " + fixed(ns_per_step(alone), 0) + "  # the controller on the recorded sensors\n";
  if (muscle_driven) y += "  muscles: " + fixed(ns_per_step(muscles), 0) + "  # the 20 MTUs\n";
  if (reflex) {
    y += "  rg: " + fixed(ns_per_step(rg), 0) + "  # rhythm generator (4 half-centres, RK4)\n";
    y += "  pf: " + fixed(ns_per_step(pf), 0) + "  # pattern formation (8 PF neurons)\n";
    y += "  reflex_laws_and_sensors: " + fixed(ns_per_step(laws), 0) +
         "  # stance detection, swing gates, delay lines, reflex laws\n";
  }
  return y;
}

}  // namespace felis::scenarios
