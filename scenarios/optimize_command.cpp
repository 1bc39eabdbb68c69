#include "scenarios/optimize_command.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/optimize/aggregate_objective.hpp"
#include "engine/optimize/analytic_objectives.hpp"
#include "engine/optimize/mpi_batch_evaluator.hpp"
#include "engine/optimize/mpi_worker.hpp"
#include "engine/optimize/mpi_world.hpp"
#include "engine/optimize/output_files.hpp"
#include "scenarios/config/config_error.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"
#include "scenarios/episode_objective.hpp"
#include "scenarios/machine_description.hpp"
#include "scenarios/pareto_record.hpp"

namespace felis::scenarios {
namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string algorithm_word(const OptimizeSpec& spec) {
  return spec.algorithm == SearchAlgorithm::cmaes ? "cmaes" : "nsga2";
}

// The command that reproduces the run (threads and --mpi never change the result).
std::string reproducing_command(const OptimizeSpec& spec) {
  std::string command = "felis optimize " + spec.file.string();
  for (const std::string& set : spec.overrides) command += " --set " + set;
  return command;
}

std::string values_text(const optimize::Objective& objective, const optimize::Evaluation& values) {
  const std::vector<std::string> names = optimize::value_names(objective);
  std::string text;
  for (std::size_t k = 0; k < names.size() && k < values.size(); ++k)
    text += (k ? ", " : "") + names[k] + " = " + optimize::format_number(values[k]);
  return text;
}

std::string answer_header(const OptimizeSpec& spec, const optimize::Objective& objective,
                          const optimize::OptimizationResult& r) {
  const unsigned population =
      spec.algorithm == SearchAlgorithm::cmaes
          ? optimize::cmaes_population(spec.cmaes, spec.free_parameters.size())
          : spec.settings.population;
  const unsigned seed =
      spec.algorithm == SearchAlgorithm::cmaes ? spec.cmaes.seed : spec.settings.seed;
  std::string header = "Made by: " + reproducing_command(spec) +
                       "\n(any --threads, with or without --mpi: the same bytes)\n";
  if (spec.algorithm == SearchAlgorithm::cmaes) {
    header += "felis optimize '" + spec.name +
              "': CMA-ES, the best candidate evaluated in the whole run.\n";
  } else {
    header += "felis optimize '" + spec.name +
              "': NSGA-II, the compromise solution of the final Pareto front,\n"
              "the front member closest to the ideal point once the objectives are normalised "
              "to [0, 1]\nover the front";
    if (spec.settings.compromise_min_steady_speed) {
      header += "'s members that reach a steady speed of " +
                optimize::format_number(*spec.settings.compromise_min_steady_speed) +
                " m/s in every scenario\n(compromise.min_steady_speed; the whole front if "
                "none does)";
    }
    header += ".\n";
  }
  header += values_text(objective, r.best_values) + "\nGeneration " +
            std::to_string(r.generations_done) + ", seed " + std::to_string(seed) +
            ", population " + std::to_string(population) +
            ".\nWall time and machine: run.yaml in the run's output folder (results/optimization/" +
            spec.name + "/ by default).";
  return header;
}

// The run's record beside its outputs: what made it, how long it took, where.
std::string run_record(const OptimizeSpec& spec, const optimize::OptimizationResult& r,
                       const std::string& evaluator) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "command" << YAML::Value << reproducing_command(spec);
  out << YAML::Key << "algorithm" << YAML::Value << algorithm_word(spec);
  out << YAML::Key << "generations_done" << YAML::Value << r.generations_done;
  out << YAML::Key << "evaluations_this_process" << YAML::Value << r.evaluations;
  out << YAML::Key << "wall_seconds_this_process" << YAML::Value
      << optimize::format_number(r.seconds);
  out << YAML::Key << "evaluator" << YAML::Value << evaluator;
  out << YAML::Key << "machine" << YAML::Value << machine_description();
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

// A scenario as written, with its free keys set to x's values, its model path made relative to
// `folder` and its controller parameters pointed at `parameters` (best.yaml).
std::string best_scenario_text(const OptimizeSpec& spec, std::size_t scenario,
                               const std::vector<double>& x, const std::filesystem::path& folder,
                               const std::filesystem::path& parameters) {
  const std::filesystem::path source = spec.scenario_files[scenario];
  // The free keys go in as `--set` overrides do (exact, shortest round-trip text).
  config::Document document = config::Document::load(source);
  config::apply_overrides(document, spec.instances->free_key_overrides(scenario, x));
  // The model as the loader finds it: relative to the file that wrote the key (a `base:` file
  // may have), not necessarily to the scenario file.
  const std::filesystem::path model = document.root().path("model");
  YAML::Node root = document.root().node();
  const std::filesystem::path at = std::filesystem::absolute(folder);
  root["model"] =
      std::filesystem::absolute(model).lexically_normal().lexically_relative(at).string();
  root["controller"]["params"] =
      std::filesystem::absolute(parameters).lexically_normal().lexically_relative(at).string();
  YAML::Emitter out;
  out << root;
  return "# " + spec.scenario_files[scenario].filename().string() + " with the values found by " +
         reproducing_command(spec) +
         "\n# (its free keys set, its controller parameters = the run's best.yaml)\n" +
         out.c_str() + "\n";
}

}  // namespace

std::unique_ptr<optimize::Objective> make_objective(const OptimizeSpec& spec) {
  if (spec.problem == OptimizeProblem::zdt1) {
    return std::make_unique<optimize::Zdt1Objective>(spec.zdt1_dimension);
  }
  if (spec.objective == ObjectiveKind::gait) {
    return std::make_unique<GaitObjective>(spec.instances, spec.terms, spec.variant_aggregate,
                                           spec.algorithm == SearchAlgorithm::cmaes);
  }
  return std::make_unique<PaperObjective>(spec.instances, spec.aggregate, spec.variant_aggregate);
}

std::string problem_signature(const OptimizeSpec& spec) {
  std::string text =
      "problem " + std::string(spec.problem == OptimizeProblem::zdt1 ? "zdt1" : "episodes") + "\n";
  if (spec.problem == OptimizeProblem::zdt1) {
    return text + "zdt1_dimension " + std::to_string(spec.zdt1_dimension) + "\n";
  }
  text += "duration " + optimize::format_number(spec.duration) + "\naggregate " +
          (spec.aggregate == optimize::Aggregate::sum ? "sum" : "worst") + "\nvariant_aggregate " +
          (spec.variant_aggregate == VariantAggregate::worst ? "worst" : "mean") + "\nobjective " +
          (spec.objective == ObjectiveKind::gait ? "gait" : "paper") + "\n";
  for (const sim::GaitTerm& t : spec.terms) {
    text += "term " + t.label + " " + sim::gait_measure_name(t.measure) + " " +
            optimize::format_number(t.lower) + " " + optimize::format_number(t.upper) + " " +
            optimize::format_number(t.tolerance) + " " + optimize::format_number(t.weight) + " " +
            (t.constraint ? "constraint" : "objective") + " " + std::to_string(t.faster) + " " +
            std::to_string(t.slower) + " " + optimize::format_number(t.factor);
    for (std::size_t s : t.scenarios) text += " " + std::to_string(s);
    text += "\n";
  }
  for (const auto& variant : spec.variants) {
    text += "variant";
    for (const std::string& set : variant) text += " " + set;
    text += "\n";
  }
  for (const FreeScenarioKey& key : spec.free_keys) text += "free " + key.name + "\n";
  text += "parameters " + spec.parameter_path.string() + "\n" + file_text(spec.parameter_path);
  if (!spec.start_from.empty())
    text += "start_from " + spec.start_from.string() + "\n" + file_text(spec.start_from);
  for (const auto& scenario : spec.scenario_files) {
    text += "scenario " + scenario.string() + "\n" + file_text(scenario);
  }
  return text;
}

std::string format_best_parameters(const OptimizeSpec& spec, const optimize::Objective& objective,
                                   const optimize::OptimizationResult& result) {
  const std::vector<double>& x = result.best_x;
  const std::string header = answer_header(spec, objective, result);
  if (spec.problem == OptimizeProblem::episodes) {
    const std::vector<double> parameters(
        x.begin(), x.end() - static_cast<std::ptrdiff_t>(spec.free_keys.size()));
    return format_parameter_file(spec.parameter_file, parameters, header);
  }
  std::string yaml;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) yaml += "# " + line + "\n";
  yaml += "parameters:\n";
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto& p = spec.free_parameters[i];
    yaml += "  " + p.name + ": {value: " + optimize::format_number(x[i]) + ", range: [" +
            optimize::format_number(p.lower) + ", " + optimize::format_number(p.upper) + "]}\n";
  }
  return yaml;
}

namespace {

// Ranks of the MPI job this process was started in by mpirun/srun (1 if none).
int launcher_ranks() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* value = std::getenv(variable)) return std::atoi(value);
  }
  return 1;
}

OptimizeCommandResult run_on_threads_or_coordinator(const OptimizeCommandOptions& options,
                                                    optimize::MpiWorld* world) {
  OptimizeSpec spec = load_optimize_spec(options.file, options.overrides);
  spec.settings.threads = options.threads;
  const std::unique_ptr<optimize::Objective> objective = make_objective(spec);

  OptimizeCommandResult out;
  out.out_dir = options.out_dir.empty() ? std::filesystem::path("results/optimization") / spec.name
                                        : options.out_dir;
  optimize::RunOptions run;
  run.out_dir = out.out_dir;
  run.resume = options.resume;
  run.progress = options.progress;
  run.signature = problem_signature(spec);
  std::unique_ptr<optimize::MpiBatchEvaluator> mpi_evaluator;
  if (world && world->size() > 1) {
    mpi_evaluator = std::make_unique<optimize::MpiBatchEvaluator>(*world, objective->dimension());
    run.evaluator = mpi_evaluator.get();
  } else if (world && options.progress) {
    *options.progress << "felis optimize: --mpi with 1 rank (not started by mpirun -n N?): "
                         "rank 0 evaluates on its own threads\n";
  }
  if (world) {
    // Said by rank 0's signal handler itself if the job is torn down (mpirun may SIGKILL rank 0
    // milliseconds after its SIGTERM); the MpiTornDown that follows is not printed again.
    world->report_tear_down(". Every finished generation is in " +
                                (out.out_dir / "checkpoint.bin").string() +
                                ", the evaluations since in evaluations.journal: run the same "
                                "command with --resume (with --mpi or --threads) to continue",
                            out.out_dir / "optimize.log");
  }
  if (spec.algorithm == SearchAlgorithm::cmaes) {
    optimize::CmaesSettings settings = spec.cmaes;
    settings.threads = options.threads;
    out.result = optimize::run_cmaes(*objective, spec.free_parameters, settings, run);
  } else {
    out.result = optimize::run_nsga2(*objective, spec.free_parameters, spec.settings, run);
  }
  const std::filesystem::path best = out.out_dir / "best.yaml";
  optimize::write_file_atomically(best, format_best_parameters(spec, *objective, out.result));
  if (spec.problem == OptimizeProblem::episodes && !spec.free_keys.empty()) {
    const std::filesystem::path folder = out.out_dir / "best_scenarios";
    for (std::size_t s = 0; s < spec.scenario_files.size(); ++s) {
      optimize::write_file_atomically(folder / (spec.instances->scenario_name(s) + ".yaml"),
                                      best_scenario_text(spec, s, out.result.best_x, folder, best));
    }
  }
  optimize::write_file_atomically(
      out.out_dir / "run.yaml",
      run_record(spec, out.result,
                 run.evaluator ? run.evaluator->description()
                               : "threads " + std::to_string(options.threads)));
  // Fig. 4 of this run: the fronts of up to five generations, first to last.
  const bool paper_front =
      spec.algorithm == SearchAlgorithm::nsga2 &&
      (spec.problem == OptimizeProblem::zdt1 || spec.objective == ObjectiveKind::paper);
  if (const auto record = paper_front ? find_optimization_record(out.out_dir) : std::nullopt)
    write_pareto_figure(*record, 5, out.out_dir / "plot", out.out_dir / "pareto.png");
  if (mpi_evaluator && options.progress) {
    const auto& counts = mpi_evaluator->evaluations_per_rank();
    std::string line = "felis optimize: evaluations per rank:";
    for (std::size_t rank = 1; rank < counts.size(); ++rank)
      line += " " + std::to_string(rank) + ": " + std::to_string(counts[rank]);
    const double batches = static_cast<double>(std::max(1ull, mpi_evaluator->batches()));
    *options.progress << line << "; " << mpi_evaluator->batches() << " batches, "
                      << 1e3 * mpi_evaluator->batch_seconds() / batches << " ms each\n";
  }
  return out;
}

// A worker rank: builds the same objective and evaluates what rank 0 sends. A failure to build
// it is reported to rank 0 (which prints it once) instead of here.
OptimizeCommandResult serve_as_worker(const OptimizeCommandOptions& options,
                                      optimize::MpiWorld& world) {
  std::unique_ptr<optimize::Objective> objective;
  std::string failure;
  try {
    const OptimizeSpec spec = load_optimize_spec(options.file, options.overrides);
    objective = make_objective(spec);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  optimize::serve_evaluations(world, objective.get(), options.threads, failure);
  OptimizeCommandResult out;
  out.worker = true;
  return out;
}

}  // namespace

OptimizeCommandResult run_optimize_command(const OptimizeCommandOptions& options) {
  if (!options.mpi) {
    if (launcher_ranks() > 1) {
      throw std::runtime_error(
          "started by mpirun/srun with " + std::to_string(launcher_ranks()) +
          " ranks but without --mpi: every rank would run the whole optimisation into the same "
          "folder; add --mpi (docs/cluster.md)");
    }
    return run_on_threads_or_coordinator(options, nullptr);
  }
  optimize::MpiWorld world;
  if (!world.is_coordinator()) return serve_as_worker(options, world);
  return run_on_threads_or_coordinator(options, &world);
}

}  // namespace felis::scenarios
