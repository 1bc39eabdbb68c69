// felis: the command line. Exit status: 0 ok, 1 run failure, 2 bad usage or configuration.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "scenarios/bench_command.hpp"
#include "scenarios/config/config_error.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario_loader.hpp"
#include "scenarios/validate_command.hpp"

namespace {

constexpr int kOk = 0;
constexpr int kRunFailure = 1;
constexpr int kBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace felis;
  CLI::App app{"felis: a neuromechanical simulator of a walking cat"};
  app.require_subcommand(1);

  CLI::App* run = app.add_subcommand("run", "Run one scenario and write its outputs");
  std::string scenario_file;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool no_render = false;
  run->add_option("scenario", scenario_file, "Scenario YAML file")->required();
  run->add_option("--out", out_dir, "Output folder (default results/runs/<scenario name>/)");
  run->add_option("--set", overrides, "Override a scalar: dotted.key=value (repeatable)");
  run->add_flag("--no-render", no_render, "Skip snapshots and video");

  CLI::App* validate = app.add_subcommand("validate", "Check configuration files, run nothing");
  std::vector<std::string> validate_files;
  validate->add_option("files", validate_files, "YAML files (scenario, model, ...)")->required();
  validate->add_option("--set", overrides, "Override a scalar: dotted.key=value (repeatable)");

  CLI::App* bench = app.add_subcommand("bench", "Measure simulation speed (prints YAML)");
  scenarios::BenchOptions bench_options;
  std::string bench_scenario = "configs/stand.yaml";
  bench->add_option("--scenario", bench_scenario, "Scenario whose model/controller is measured")
      ->capture_default_str();
  bench->add_option("--steps", bench_options.steps, "Physics steps per timed run")
      ->capture_default_str();
  bench->add_option("--repeats", bench_options.repeats, "Timed runs (median reported)")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }

  try {
    if (*run) {
      const scenarios::ScenarioSpec spec = scenarios::load_scenario(scenario_file, overrides);
      scenarios::RunOptions options;
      options.out_dir = out_dir.empty() ? std::filesystem::path("results/runs") / spec.name
                                        : std::filesystem::path(out_dir);
      options.render = !no_render;
      const sim::EpisodeResult result = scenarios::run_scenario(spec, options);
      std::cout << "felis run: " << spec.name << ": " << result.summary.steps << " steps, "
                << (result.summary.fell ? "fell at t = " + std::to_string(result.summary.t_stop)
                                        : std::string("did not fall"))
                << ", distance " << result.summary.distance << " m -> " << options.out_dir.string()
                << "\n";
      return kOk;
    }
    if (*validate) return scenarios::validate_files(validate_files, overrides) ? kOk : kBadInput;
    if (*bench) {
      bench_options.scenario = bench_scenario;
      std::cout << scenarios::run_bench(bench_options);
      return kOk;
    }
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "felis: error: " << e.what() << "\n";
    return kRunFailure;
  }
  return kBadInput;
}
