// felis: the command line. Exit status: 0 ok, 1 run failure, 2 bad usage or configuration.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "engine/common/atomic_file.hpp"
#include "engine/common/temporary_files.hpp"
#include "engine/optimize/mpi_world.hpp"
#include "scenarios/bench_command.hpp"
#include "scenarios/config/config_error.hpp"
#include "scenarios/export_command.hpp"
#include "scenarios/figures_command.hpp"
#include "scenarios/muscle_bench_scenario.hpp"
#include "scenarios/optimize_command.hpp"
#include "scenarios/parameter_defaults.hpp"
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
  std::string validate_get;
  validate->add_option("--get", validate_get,
                       "Print the value of dotted.key (one file; model.<path> reads a "
                       "scenario's model) instead of 'ok'");

  CLI::App* bench = app.add_subcommand("bench", "Measure simulation speed (prints YAML)");
  scenarios::BenchOptions bench_options;
  std::string bench_scenario = "configs/walk.yaml";
  bench->add_option("--scenario", bench_scenario, "Scenario whose model/controller is measured")
      ->capture_default_str();
  bench->add_option("--steps", bench_options.steps, "Physics steps per timed run")
      ->capture_default_str();
  bench->add_option("--repeats", bench_options.repeats, "Timed runs (median reported)")
      ->capture_default_str();

  CLI::App* export_cmd =
      app.add_subcommand("export", "Write the cat of a model file for another engine");
  scenarios::ExportOptions export_options;
  std::string export_model, export_out;
  export_cmd->add_option("--mjcf", export_model, "Model YAML to write as MuJoCo MJCF")->required();
  export_cmd->add_option("--out", export_out, "Output file (written atomically; default stdout)");

  CLI::App* figures = app.add_subcommand("figures", "Regenerate the paper's figures 4-8");
  scenarios::FiguresOptions figures_options;
  std::vector<std::string> figure_scenarios;
  std::string figures_out = figures_options.out_dir.string();
  std::string figures_record = figures_options.optimization.string();
  std::string figures_check;
  bool figures_no_video = false;
  figures->add_option("--out", figures_out, "Output folder")->capture_default_str();
  figures->add_option("--scenario", figure_scenarios,
                      "Gait scenario (repeatable; default configs/walk, slow, trot .yaml)");
  figures->add_option("--set", figures_options.overrides, "Override for every scenario");
  figures->add_option("--optimization", figures_record, "Optimisation record for fig4")
      ->capture_default_str();
  figures
      ->add_option("--generations", figures_options.pareto_generations, "Generations drawn in fig4")
      ->capture_default_str();
  figures->add_option("--check", figures_check, "Fail if metrics.yaml drifts from this file");
  figures->add_flag("--skip-missing", figures_options.skip_missing,
                    "Skip figures whose inputs are missing instead of failing");
  figures->add_flag("--no-video", figures_no_video, "Do not write the gait runs' videos");

  CLI::App* optimize =
      app.add_subcommand("optimize", "NSGA-II or CMA-ES over a parameter set (pagmo2)");
  scenarios::OptimizeCommandOptions optimize_options;
  std::string optimize_file;
  optimize->add_option("file", optimize_file, "Optimisation YAML (configs/optimize.yaml)")
      ->required();
  optimize->add_option("--out", out_dir, "Output folder (default results/optimization/<name>/)");
  optimize->add_option("--threads", optimize_options.threads, "Evaluation threads (0 = all cores)");
  optimize->add_flag("--resume", optimize_options.resume, "Continue from the folder's checkpoint");
  optimize->add_flag("--mpi", optimize_options.mpi,
                     "Under mpirun: rank 0 optimises, the others evaluate (docs/cluster.md)");
  optimize->add_option("--set", optimize_options.overrides, "Override: dotted.key=value");

  CLI::App* params = app.add_subcommand("params", "The controller's parameter list");
  std::string defaults_file;
  CLI::Option* write_defaults =
      params
          ->add_option("--write-defaults", defaults_file,
                       "Write every parameter and option with its default, Table I range and "
                       "printed value (configs/params/paper.yaml) to FILE, or to stdout")
          ->expected(0, 1);
  params->require_option(1);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  // A run killed with SIGTERM or SIGINT leaves no temporary file (video, PNG, CSV, ...).
  temporary_files::remove_on_termination_signals();

  try {
    if (*run && scenarios::is_muscle_bench(scenario_file)) {
      const scenarios::MuscleBenchSpec bench_spec =
          scenarios::load_muscle_bench(scenario_file, overrides);
      const std::filesystem::path dir = scenarios::run_output_dir(out_dir, bench_spec.name);
      const muscle::BenchSample last = scenarios::run_muscle_bench_scenario(bench_spec, dir);
      std::cout << "felis run: " << bench_spec.name << ": muscle bench, final force " << last.force
                << " N -> " << dir.string() << "\n";
      return kOk;
    }
    if (*run) {
      const scenarios::ScenarioSpec spec = scenarios::load_scenario(scenario_file, overrides);
      scenarios::RunOptions options;
      options.out_dir = scenarios::run_output_dir(out_dir, spec.name);
      options.render = !no_render;
      const sim::EpisodeResult result = scenarios::run_scenario(spec, options);
      std::cout << "felis run: " << spec.name << ": " << result.summary.steps << " steps, "
                << (result.summary.fell ? "fell at t = " + std::to_string(result.summary.t_stop)
                                        : std::string("did not fall"))
                << ", distance " << result.summary.distance << " m -> " << options.out_dir.string()
                << "\n";
      return kOk;
    }
    if (*optimize) {
      optimize_options.file = optimize_file;
      optimize_options.out_dir = out_dir;
      optimize_options.progress = &std::cerr;
      const scenarios::OptimizeCommandResult r = scenarios::run_optimize_command(optimize_options);
      if (r.worker) return kOk;  // an MPI worker rank: rank 0 reports
      std::cout << "felis optimize: " << r.result.pareto.size() << " solutions on the front after "
                << r.result.generations_done << " generations -> " << r.out_dir.string() << "\n";
      return kOk;
    }
    if (*figures) {
      figures_options.out_dir = figures_out;
      figures_options.optimization = figures_record;
      figures_options.check = figures_check;
      figures_options.video = !figures_no_video;
      if (!figure_scenarios.empty())
        figures_options.scenarios.assign(figure_scenarios.begin(), figure_scenarios.end());
      return scenarios::run_figures_command(figures_options);
    }
    if (*params && write_defaults->count() > 0) {
      const std::string text = scenarios::default_parameter_file();
      if (defaults_file.empty()) {
        std::cout << text;
      } else {
        write_file_atomically(defaults_file, text);
        std::cout << "felis params: wrote " << defaults_file << "\n";
      }
      return kOk;
    }
    if (*export_cmd) {
      export_options.mjcf_model = export_model;
      export_options.out = export_out;
      const std::string document = scenarios::run_export(export_options);
      if (export_out.empty()) std::cout << document;
      return kOk;
    }
    if (*validate) {
      if (!validate_get.empty() && validate_files.size() != 1) {
        std::cerr << "felis validate: --get reads one file, got " << validate_files.size() << "\n";
        return kBadInput;
      }
      return scenarios::validate_files(validate_files, overrides, validate_get) ? kOk : kBadInput;
    }
    if (*bench) {
      bench_options.scenario = bench_scenario;
      std::cout << scenarios::run_bench(bench_options);
      return kOk;
    }
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const optimize::MpiTornDown& e) {
    // Rank 0's signal handler has usually written it already (optimize.log too).
    if (!e.reported()) std::cerr << "felis: error: " << e.what() << "\n";
    return kRunFailure;
  } catch (const std::exception& e) {
    std::cerr << "felis: error: " << e.what() << "\n";
    return kRunFailure;
  }
  return kBadInput;
}
