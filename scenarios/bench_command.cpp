#include "scenarios/bench_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "engine/body/cat_body.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

template <class StepFn>
double median_steps_per_second(long steps, int repeats, StepFn&& run_once) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    run_once(steps);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rates.push_back(steps / seconds);
  }
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", v);
  return buffer;
}

}  // namespace

std::string run_bench(const BenchOptions& options) {
  const ScenarioSpec spec = load_scenario(options.scenario);
  const body::WorldSpec& world = spec.episode.world;

  // Bare physics: the cat on the ground with zero actuator torques (passive forces only); it
  // collapses and lies, so its contacts differ from a standing or walking cat's.
  const double bare = median_steps_per_second(options.steps, options.repeats, [&](long steps) {
    body::CatBody cat(spec.episode.model, world);
    for (long i = 0; i < steps; ++i) cat.step();
  });
  // Full step: the scenario's controller computing torques every step. Its torques are kept so
  // that the same motion can be replayed on the bare physics below.
  std::vector<sim::JointTorques> recorded;
  const double full = median_steps_per_second(options.steps, options.repeats, [&](long steps) {
    body::CatBody cat(spec.episode.model, world);
    std::unique_ptr<sim::Controller> controller = make_controller(spec);
    controller->reset(cat.sensors());
    sim::JointTorques torques{};
    const bool keep = recorded.empty();
    for (long i = 0; i < steps; ++i) {
      controller->update(cat.sensors(), world.timestep, torques);
      cat.set_joint_torques(torques);
      cat.step();
      if (keep) recorded.push_back(torques);
    }
  });
  // Replay: the physics of exactly that motion (same contacts), without the controller. The
  // runs are deterministic, so full / replay is the controller's and the muscles' share.
  const double replay = median_steps_per_second(options.steps, options.repeats, [&](long steps) {
    body::CatBody cat(spec.episode.model, world);
    for (long i = 0; i < steps; ++i) {
      cat.set_joint_torques(recorded[i]);
      cat.step();
    }
  });

  std::string y;
  y += "scenario: " + spec.file.string() + "\n";
  y += "controller: " + spec.controller.type + "\n";
  y += "timestep: " + std::to_string(world.timestep) + "\n";
  y += "solver_iterations: " + std::to_string(world.solver_iterations) + "\n";
  y += "steps_per_run: " + std::to_string(options.steps) + "\n";
  y += "runs: " + std::to_string(options.repeats) + "  # median reported, one core\n";
  y += "bare_steps_per_s: " + num(bare) + "\n";
  y += "replay_steps_per_s: " + num(replay) +
       "  # physics of the full run's motion, no controller\n";
  y += "full_steps_per_s: " + num(full) + "  # controller + muscles + physics\n";
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3f", full / bare);
  y += std::string("full_over_bare: ") + ratio +
       "  # bare lies collapsed (other contacts): compare full_over_replay\n";
  std::snprintf(ratio, sizeof ratio, "%.3f", full / replay);
  y += std::string("full_over_replay: ") + ratio + "\n";
  std::snprintf(ratio, sizeof ratio, "%.1f", bare * world.timestep);
  y += std::string("realtime_factor: ") + ratio + "  # bare simulated seconds per wall second\n";
  return y;
}

}  // namespace felis::scenarios
