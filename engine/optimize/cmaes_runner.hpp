// `felis optimize --algorithm cmaes`: pagmo2's CMA-ES (full covariance, Hansen's default rates)
// over an Objective with one objective, one generation at a time, with optional IPOP restarts.
// pagmo 2.18's cmaes evaluates its candidates one by one; to evaluate a whole generation in
// parallel (threads or MPI), each generation is first sampled by a copy of the algorithm that
// only records its candidates, the batch is evaluated through the BatchEvaluator, and the real
// algorithm then steps on the cached results. The copy draws exactly what the original will
// draw (same state, same random engine), so the result is the sequential algorithm's, at any
// thread count. Files written into RunOptions::out_dir: docs/optimize.md.
#pragma once

#include <string>
#include <vector>

#include "engine/optimize/objective.hpp"
#include "engine/optimize/search_run.hpp"

namespace felis::optimize {

enum class CmaesRestarts {
  none,  ///< One run; it stops early when pagmo's ftol/xtol tests say it has converged.
  ipop   ///< IPOP (Auger & Hansen 2005): on convergence, restart with a doubled population.
};

struct CmaesSettings {
  /// Candidates per generation (lambda), at least 5 (pagmo); 0 = Hansen's default
  /// 4 + floor(3 ln n) for n free parameters. Default 0.
  unsigned population = 0;
  /// Generations in all, restarts included, after the initial population. Default 100.
  unsigned generations = 100;
  unsigned seed = 1;  ///< Seeds the initial population and the algorithm. Default 1.
  /// Initial step size as a fraction of each parameter's range (pagmo scales the covariance by
  /// the ranges), in (0, 1]. Default 0.1.
  double sigma0 = 0.1;
  CmaesRestarts restarts = CmaesRestarts::none;  ///< Default none.
  unsigned max_restarts = 9;                     ///< IPOP: at most this many restarts. Default 9.
  /// Convergence tests (pagmo's): the spread of a generation's costs below ftol, or a sampled
  /// step shorter than xtol (parameter units). Defaults 1e-6 and 1e-6.
  double ftol = 1e-6;
  double xtol = 1e-6;
  unsigned threads = 0;  ///< Evaluation threads, 0 = all hardware threads. Never changes results.
};

/// The population a run uses: settings.population, or the default for `dimension` variables.
unsigned cmaes_population(const CmaesSettings& settings, std::size_t dimension);

/// "" if these settings and bounds can run; otherwise the reason, in our words.
std::string cmaes_settings_problem(const CmaesSettings& settings,
                                   const std::vector<FreeParameter>& parameters);

/// Runs (or, with options.resume, continues) the search from the parameters' `value`s. The
/// answer (result.best_x) is the best candidate evaluated in the whole run (ties: the first).
/// Throws std::invalid_argument for settings problems, an objective with more than one
/// objective and a checkpoint made with other settings; std::runtime_error for file problems.
OptimizationResult run_cmaes(const Objective& objective,
                             const std::vector<FreeParameter>& parameters,
                             const CmaesSettings& settings, const RunOptions& options);

}  // namespace felis::optimize
