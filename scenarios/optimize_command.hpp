// `felis optimize OPT.yaml [--out DIR] [--threads N] [--resume] [--mpi] [--set k=v]`: NSGA-II or
// CMA-ES over a parameter set and free scenario keys (engine/optimize), each candidate evaluated
// on the file's scenarios and variants. Writes generations/gen_NNNN.csv, progress.csv, pareto.csv,
// best.yaml, best_scenarios/ (when scenario keys are free), run.yaml, optimize.log and
// checkpoint.bin into the output folder (default results/optimization/<name>/). Details:
// docs/optimize.md; --mpi (under mpirun): docs/cluster.md.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "engine/optimize/nsga2_runner.hpp"
#include "engine/optimize/objective.hpp"
#include "scenarios/optimize_loader.hpp"

namespace felis::scenarios {

struct OptimizeCommandOptions {
  std::filesystem::path file;          ///< The optimisation YAML. Required.
  std::vector<std::string> overrides;  ///< --set dotted.key=value, in order. Default none.
  std::filesystem::path out_dir;       ///< --out; empty = results/optimization/<name>/.
  unsigned threads = 0;  ///< --threads; 0 = all hardware threads (with --mpi: 1 per worker rank).
  bool resume = false;   ///< --resume: continue from the folder's checkpoint.
  /// --mpi: rank 0 optimises and writes, the other ranks evaluate (docs/cluster.md). Default off.
  bool mpi = false;
  std::ostream* progress = nullptr;  ///< Progress lines (felis passes &std::cerr).
};

struct OptimizeCommandResult {
  std::filesystem::path out_dir;        ///< Where the outputs went.
  optimize::OptimizationResult result;  ///< Final population, front and compromise.
  /// --mpi on a rank other than 0: it only evaluated; out_dir and result are empty.
  bool worker = false;
};

/// The objective a spec describes: ZDT1, or the episodes on its scenarios (aggregated).
std::unique_ptr<optimize::Objective> make_objective(const OptimizeSpec& spec);

/// Text a resume must agree with beyond the algorithm's settings: problem, duration, aggregates,
/// objective and terms, variants, free keys, and the full text of the parameter set, start_from
/// and every scenario file.
std::string problem_signature(const OptimizeSpec& spec);

/// best.yaml: the answer (NSGA-II's compromise, CMA-ES's best) in the parameter-file format
/// (problem: zdt1: a `parameters:` map of x1..xn in the same format), with a header that names
/// the command that reproduces it.
std::string format_best_parameters(const OptimizeSpec& spec, const optimize::Objective& objective,
                                   const optimize::OptimizationResult& result);

/// Loads the file, runs (or resumes) the optimisation and writes every output. Throws
/// config::ConfigError for bad input (file:line:col) and std::exception for run failures
/// (with --mpi: optimize::MpiUnavailable in a build without MPI; on rank 0 only, the workers
/// return quietly, so that one message is printed).
OptimizeCommandResult run_optimize_command(const OptimizeCommandOptions& options);

}  // namespace felis::scenarios
