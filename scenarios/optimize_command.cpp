#include "scenarios/optimize_command.hpp"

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
#include "scenarios/episode_objective.hpp"
#include "scenarios/pareto_record.hpp"

namespace felis::scenarios {
namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string compromise_header(const OptimizeSpec& spec, const optimize::OptimizationResult& r) {
  const auto& f = r.f[r.compromise];
  return "felis optimize '" + spec.name + "' (" + spec.file.string() +
         "): the compromise solution of the final Pareto front,\n"
         "the front member closest to the ideal point once F1 and F2 are normalised to [0, 1]\n"
         "over the front. F1 = " +
         optimize::format_number(f[0]) + ", F2 = " + optimize::format_number(f[1]) +
         ", generation " + std::to_string(r.generations_done) + ", seed " +
         std::to_string(spec.settings.seed) + ", population " +
         std::to_string(spec.settings.population) + ".";
}

}  // namespace

std::unique_ptr<optimize::Objective> make_objective(const OptimizeSpec& spec) {
  if (spec.problem == OptimizeProblem::zdt1) {
    return std::make_unique<optimize::Zdt1Objective>(spec.zdt1_dimension);
  }
  std::vector<std::shared_ptr<const optimize::Objective>> parts;
  for (const ScenarioSpec& scenario : spec.scenarios)
    parts.push_back(std::make_shared<EpisodeObjective>(scenario, spec.parameter_file));
  return std::make_unique<optimize::AggregateObjective>(std::move(parts), spec.aggregate);
}

std::string problem_signature(const OptimizeSpec& spec) {
  std::string text =
      "problem " + std::string(spec.problem == OptimizeProblem::zdt1 ? "zdt1" : "episodes") + "\n";
  if (spec.problem == OptimizeProblem::zdt1) {
    return text + "zdt1_dimension " + std::to_string(spec.zdt1_dimension) + "\n";
  }
  text += "duration " + optimize::format_number(spec.duration) + "\naggregate " +
          (spec.aggregate == optimize::Aggregate::sum ? "sum" : "worst") + "\n";
  text += "parameters " + spec.parameter_path.string() + "\n" + file_text(spec.parameter_path);
  for (const auto& scenario : spec.scenario_files) {
    text += "scenario " + scenario.string() + "\n" + file_text(scenario);
  }
  return text;
}

std::string format_best_parameters(const OptimizeSpec& spec,
                                   const optimize::OptimizationResult& result) {
  const std::vector<double>& x = result.x[result.compromise];
  const std::string header = compromise_header(spec, result);
  if (spec.problem == OptimizeProblem::episodes) {
    return format_parameter_file(spec.parameter_file, x, header);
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
  out.result = optimize::run_nsga2(*objective, spec.free_parameters, spec.settings, run);
  optimize::write_file_atomically(out.out_dir / "best.yaml",
                                  format_best_parameters(spec, out.result));
  // Fig. 4 of this run: the fronts of up to five generations, first to last.
  if (const auto record = find_optimization_record(out.out_dir))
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
