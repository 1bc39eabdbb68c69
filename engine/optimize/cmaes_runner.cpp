// CMA-ES through pagmo2 (see cmaes_runner.hpp for how a generation is evaluated in parallel).
#include "engine/optimize/cmaes_runner.hpp"

#include <algorithm>
#include <boost/serialization/map.hpp>
#include <boost/serialization/vector.hpp>
#include <cmath>
#include <map>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/optimize/output_files.hpp"
#include "engine/optimize/pagmo_checkpoint.hpp"

namespace felis::optimize::detail {

// What the pagmo problem answers while the algorithm steps: in `recording` mode every x asked
// for is noted and gets a dummy cost (the sampling pass of a generation copy); otherwise the
// cost is looked up among the evaluations made for this generation.
struct CandidateCache {
  bool recording = false;
  std::vector<std::vector<double>> asked;
  std::map<std::vector<double>, Evaluation> evaluated;
};

struct CachedCostProblem {
  CandidateCache* cache = nullptr;
  pagmo::vector_double lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (cache->recording) {
      cache->asked.push_back(x);
      return {0.0};
    }
    const auto it = cache->evaluated.find(x);
    if (it == cache->evaluated.end())
      throw std::logic_error("CMA-ES asked for a candidate its sampling pass did not draw");
    return {it->second.front()};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
  std::string get_name() const { return "felis cached cost"; }
  template <typename Archive>
  void serialize(Archive& archive, unsigned) {
    pagmo::detail::archive(archive, lower, upper);
  }
};

}  // namespace felis::optimize::detail

PAGMO_S11N_PROBLEM_EXPORT(felis::optimize::detail::CachedCostProblem)

namespace felis::optimize {
namespace {

constexpr const char* kCheckpointMagic = "felis-optimize-cmaes-checkpoint-1";

// The state of a run between generations (all of it goes into checkpoint.bin).
struct CmaesState {
  unsigned generation = 0;             // generations done (0 = the initial population)
  unsigned restart = 0;                // restarts done
  unsigned population = 0;             // lambda of the current run
  unsigned long long evaluations = 0;  // logical count (population sizes summed)
  bool converged = false;              // no restart left after convergence: the run is over
  std::vector<double> best_x;          // best candidate of the whole run
  Evaluation best_values;
  std::vector<Evaluation> population_values;  // of the algorithm's current population
};

std::string run_signature(const CmaesSettings& s, unsigned population,
                          const std::vector<FreeParameter>& parameters, const Objective& objective,
                          const std::string& extra) {
  std::ostringstream text;
  text << "algorithm cmaes\npopulation " << population << "\nseed " << s.seed << "\nsigma0 "
       << format_number(s.sigma0) << "\nrestarts "
       << (s.restarts == CmaesRestarts::ipop ? "ipop" : "none") << " " << s.max_restarts
       << "\nftol " << format_number(s.ftol) << "\nxtol " << format_number(s.xtol) << "\n";
  for (const FreeParameter& p : parameters) {
    text << "parameter " << p.name << " " << format_number(p.lower) << " " << format_number(p.upper)
         << " " << format_number(p.value) << "\n";
  }
  text << objective_signature(objective) << extra;
  return text.str();
}

// A run's (or a restart's) initial population: `centre` itself, then centre + sigma0 x range x
// N(0, 1) clipped to the range, deterministic in (seed, restart).
std::vector<std::vector<double>> initial_candidates(const CmaesSettings& s, unsigned population,
                                                    unsigned restart,
                                                    const std::vector<double>& centre,
                                                    const std::vector<FreeParameter>& params) {
  std::mt19937_64 random(static_cast<std::uint64_t>(s.seed) * 1000003u + restart);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<double>> xs{centre};
  while (xs.size() < population) {
    std::vector<double> x;
    for (std::size_t j = 0; j < params.size(); ++j) {
      const double step = s.sigma0 * (params[j].upper - params[j].lower) * normal(random);
      x.push_back(std::clamp(centre[j] + step, params[j].lower, params[j].upper));
    }
    xs.push_back(std::move(x));
  }
  return xs;
}

pagmo::cmaes make_algorithm(const CmaesSettings& s, unsigned restart) {
  // gen 1: one generation per evolve(); memory: keep mean, covariance and paths between calls;
  // force_bounds: candidates are clipped to the ranges (episodes need valid parameters).
  return pagmo::cmaes(1u, -1, -1, -1, -1, s.sigma0, s.ftol, s.xtol, true, true,
                      s.seed + 7919u * restart + 1u);
}

}  // namespace

unsigned cmaes_population(const CmaesSettings& settings, std::size_t dimension) {
  if (settings.population > 0) return settings.population;
  return 4u + static_cast<unsigned>(std::floor(3.0 * std::log(static_cast<double>(dimension))));
}

std::string cmaes_settings_problem(const CmaesSettings& s,
                                   const std::vector<FreeParameter>& parameters) {
  if (parameters.empty()) return "the parameter set has no free parameter (none has a range)";
  if (cmaes_population(s, parameters.size()) < 5) {
    return "population must be at least 5 (pagmo's CMA-ES), got " +
           std::to_string(cmaes_population(s, parameters.size()));
  }
  if (!(s.sigma0 > 0.0 && s.sigma0 <= 1.0)) {
    return "sigma0 must be in (0, 1] (a fraction of each range), got " + format_number(s.sigma0);
  }
  if (!(s.ftol >= 0.0) || !(s.xtol >= 0.0)) return "ftol and xtol must be >= 0";
  for (const FreeParameter& p : parameters) {
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper)) {
      return "parameter " + p.name + ": range [" + format_number(p.lower) + ", " +
             format_number(p.upper) + "] is empty";
    }
    if (!(p.value >= p.lower && p.value <= p.upper)) {
      return "parameter " + p.name + ": start value " + format_number(p.value) +
             " is outside its range";
    }
  }
  return "";
}

OptimizationResult run_cmaes(const Objective& objective,
                             const std::vector<FreeParameter>& parameters,
                             const CmaesSettings& settings, const RunOptions& options) {
  if (const std::string problem = cmaes_settings_problem(settings, parameters); !problem.empty())
    throw std::invalid_argument(problem);
  if (objective.dimension() != parameters.size()) {
    throw std::invalid_argument("objective dimension " + std::to_string(objective.dimension()) +
                                " differs from the " + std::to_string(parameters.size()) +
                                " free parameters");
  }
  if (objective.objective_count() != 1) {
    throw std::invalid_argument("CMA-ES minimises one objective, the objective has " +
                                std::to_string(objective.objective_count()) +
                                ": sum the terms (objective: gait) or use algorithm: nsga2");
  }
  const unsigned first_population = cmaes_population(settings, parameters.size());
  SearchRunSetup run(options, settings.threads, parameters, objective);
  const std::string signature =
      run_signature(settings, first_population, parameters, objective, options.signature);
  ProgressReporter progress(options, run.files, settings.generations, run.value_names, 1,
                            run.computed);

  detail::CandidateCache cache;
  detail::CachedCostProblem udp;
  udp.cache = &cache;
  for (const FreeParameter& p : parameters) {
    udp.lower.push_back(p.lower);
    udp.upper.push_back(p.upper);
  }

  CmaesState state;
  pagmo::cmaes algorithm;
  pagmo::population population;

  // Evaluates a batch and keeps the run's best (lowest cost; ties: the earlier candidate).
  auto evaluate = [&](const std::vector<std::vector<double>>& xs) {
    std::vector<Evaluation> values =
        evaluate_journalled(objective, run.evaluator, run.journal, xs, run.computed);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (state.best_values.empty() || values[i][0] < state.best_values[0]) {
        state.best_x = xs[i];
        state.best_values = values[i];
      }
    }
    state.evaluations += xs.size();
    return values;
  };

  auto finish_generation = [&](const std::string& extra) {
    const std::vector<Evaluation>& values = state.population_values;
    const std::vector<std::size_t> order = order_by_first_objective(values);
    std::vector<std::size_t> rank(values.size());
    for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = r;
    write_file_atomically(
        run.files.generations / generation_file_name(state.generation),
        format_population_csv(run.names, run.value_names, population.get_x(), values, rank));
    const unsigned long long remaining =
        static_cast<unsigned long long>(settings.generations -
                                        std::min(state.generation, settings.generations)) *
        state.population;
    progress.generation_done(state.generation, state.evaluations, remaining, state.best_values,
                             extra);
    detail::save_checkpoint(run.files.checkpoint, kCheckpointMagic, signature, [&](auto& archive) {
      archive << state.generation << state.restart << state.population << state.evaluations
              << state.converged << state.best_x << state.best_values << state.population_values
              << algorithm << population;
    });
    run.journal.clear();  // every evaluation of this generation is now in the checkpoint
  };

  // A fresh run (or restart) of `lambda` candidates around `centre`: its initial population is
  // one generation.
  auto start_run = [&](unsigned lambda, const std::vector<double>& centre) {
    state.population = lambda;
    algorithm = make_algorithm(settings, state.restart);
    const std::vector<std::vector<double>> xs =
        initial_candidates(settings, lambda, state.restart, centre, parameters);
    state.population_values = evaluate(xs);
    cache.recording = false;
    cache.evaluated.clear();
    for (std::size_t i = 0; i < xs.size(); ++i) cache.evaluated[xs[i]] = state.population_values[i];
    population = pagmo::population(pagmo::problem(udp), 0u, settings.seed);
    for (const auto& x : xs) population.push_back(x);  // costs from the cache
  };

  if (run.resuming) {
    detail::load_checkpoint(run.files.checkpoint, kCheckpointMagic, signature, [&](auto& archive) {
      archive >> state.generation >> state.restart >> state.population >> state.evaluations >>
          state.converged >> state.best_x >> state.best_values >> state.population_values >>
          algorithm >> population;
    });
    population.get_problem().extract<detail::CachedCostProblem>()->cache = &cache;
    progress.keep_rows_up_to(state.generation);
    progress.note("resumed from " + run.files.checkpoint.string() + " after generation " +
                  std::to_string(state.generation) + " (" + std::to_string(run.journal.size()) +
                  " evaluations of the next one recorded)");
  } else {
    progress.note("starting: CMA-ES, population " + std::to_string(first_population) + ", " +
                  std::to_string(settings.generations) + " generations, seed " +
                  std::to_string(settings.seed) + ", sigma0 " + format_number(settings.sigma0) +
                  ", restarts " + (settings.restarts == CmaesRestarts::ipop ? "ipop" : "none") +
                  ", " + std::to_string(parameters.size()) + " free parameters, " +
                  run.evaluator.description());
    progress.clear_rows();
    std::vector<double> start;
    for (const FreeParameter& p : parameters) start.push_back(p.value);
    start_run(first_population, start);
    finish_generation("");
  }

  while (state.generation < settings.generations && !state.converged) {
    // The sampling pass: a copy of the algorithm draws this generation's candidates.
    cache.recording = true;
    cache.asked.clear();
    {
      pagmo::cmaes sampler = algorithm;
      pagmo::population scratch = population;
      sampler.evolve(scratch);
    }
    cache.recording = false;
    std::string extra;
    if (cache.asked.empty()) {  // pagmo's ftol/xtol tests: this run has converged
      if (settings.restarts == CmaesRestarts::ipop && state.restart < settings.max_restarts) {
        ++state.restart;
        ++state.generation;
        start_run(state.population * 2, state.best_x);
        finish_generation("restart " + std::to_string(state.restart) + ", population " +
                          std::to_string(state.population));
        continue;
      }
      state.converged = true;
      progress.note("converged after generation " + std::to_string(state.generation) +
                    " (ftol/xtol) with no restart left: stopping");
      break;
    }
    const std::vector<Evaluation> values = evaluate(cache.asked);
    cache.evaluated.clear();
    for (std::size_t i = 0; i < cache.asked.size(); ++i)
      cache.evaluated[cache.asked[i]] = values[i];
    population = algorithm.evolve(population);
    ++state.generation;
    state.population_values.clear();
    for (const auto& x : population.get_x())
      state.population_values.push_back(cache.evaluated.at(x));
    if (state.restart > 0) extra = "restart " + std::to_string(state.restart);
    finish_generation(extra);
  }

  OptimizationResult result;
  result.x = population.get_x();
  result.values = state.population_values;
  result.objectives = 1;
  const std::vector<std::size_t> order = order_by_first_objective(result.values);
  result.rank.assign(result.values.size(), 0);
  for (std::size_t r = 0; r < order.size(); ++r) result.rank[order[r]] = r;
  result.pareto = {order.front()};
  result.compromise = order.front();
  result.best_x = state.best_x;
  result.best_values = state.best_values;
  result.generations_done = state.generation;
  result.evaluations = run.computed.load();
  result.seconds = progress.seconds();
  write_file_atomically(run.files.pareto,
                        format_population_csv(run.names, run.value_names, {result.best_x},
                                              {result.best_values}, {0}));
  char cost[32];
  std::snprintf(cost, sizeof cost, "%.6g", result.best_values[0]);
  progress.note("done: best " + run.value_names[0] + " " + cost + ", " +
                std::to_string(result.evaluations) + " evaluations in " +
                format_duration(result.seconds) + " -> " + run.files.pareto.string());
  return result;
}

}  // namespace felis::optimize
