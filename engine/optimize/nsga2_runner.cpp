// NSGA-II through pagmo2 (pagmo's headers are slow to compile: only this file and
// cmaes_runner.cpp include them).
#include "engine/optimize/nsga2_runner.hpp"

#include <algorithm>
#include <boost/serialization/map.hpp>
#include <boost/serialization/vector.hpp>
#include <cmath>
#include <map>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/optimize/output_files.hpp"
#include "engine/optimize/pagmo_checkpoint.hpp"
#include "engine/optimize/pareto_front.hpp"

namespace felis::optimize::detail {

// The pagmo user-defined problem: our Objective behind pagmo's interface (its objectives only;
// the measures travel beside, in EvaluationStore). Only the bounds and the objective count are
// serialised; the objective pointer is re-attached after a checkpoint is loaded.
struct ObjectiveProblem {
  const Objective* objective = nullptr;
  pagmo::vector_double lower, upper;
  pagmo::vector_double::size_type objectives = 2;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const Evaluation f = finite_or_worst(objective->evaluate(x), objectives);
    return pagmo::vector_double(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(objectives));
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
  pagmo::vector_double::size_type get_nobj() const { return objectives; }
  // Objective::evaluate is thread-safe, so one problem object serves every thread.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  std::string get_name() const { return "felis objective"; }
  template <typename Archive>
  void serialize(Archive& archive, unsigned) {
    pagmo::detail::archive(archive, lower, upper, objectives);
  }
};

// Every value (objectives and measures) of the evaluations of a run, by exact x: what the
// generation files report for each member of a population.
class EvaluationStore {
 public:
  void put(const std::vector<double>& x, const Evaluation& values) { values_[x] = values; }
  const Evaluation& at(const std::vector<double>& x) const {
    const auto it = values_.find(x);
    if (it == values_.end()) throw std::logic_error("EvaluationStore: x never evaluated");
    return it->second;
  }
  // Keeps only the members of `population` (after each generation).
  void keep_only(const std::vector<pagmo::vector_double>& population) {
    std::map<std::vector<double>, Evaluation> kept;
    for (const auto& x : population) kept[x] = at(x);
    values_ = std::move(kept);
  }
  template <typename Archive>
  void serialize(Archive& archive, unsigned) {
    archive& values_;
  }

 private:
  std::map<std::vector<double>, Evaluation> values_;
};

// The batch fitness evaluator: a BatchEvaluator (threads or MPI) through the journal (a
// generation interrupted by a kill is answered from it). Not serialised (the pointers are set
// again after a load). The name predates the MPI evaluator and is kept: pagmo stores it in
// checkpoint.bin.
struct JournalledThreadBfe {
  BatchEvaluator* evaluator = nullptr;
  EvaluationJournal* journal = nullptr;
  std::atomic<unsigned long long>* computed = nullptr;
  EvaluationStore* store = nullptr;

  pagmo::vector_double operator()(const pagmo::problem& problem,
                                  const pagmo::vector_double& batch) const {
    const std::size_t dimension = problem.get_nx();
    const std::size_t count = batch.size() / dimension;
    const ObjectiveProblem& udp = *problem.extract<ObjectiveProblem>();
    std::vector<std::vector<double>> xs;
    for (std::size_t i = 0; i < count; ++i) {
      xs.emplace_back(batch.begin() + static_cast<std::ptrdiff_t>(i * dimension),
                      batch.begin() + static_cast<std::ptrdiff_t>((i + 1) * dimension));
    }
    const std::vector<Evaluation> values =
        evaluate_journalled(*udp.objective, *evaluator, *journal, xs, *computed);
    pagmo::vector_double fitness;
    for (std::size_t i = 0; i < count; ++i) {
      store->put(xs[i], values[i]);
      fitness.insert(fitness.end(), values[i].begin(),
                     values[i].begin() + static_cast<std::ptrdiff_t>(udp.objectives));
    }
    problem.increment_fevals(count);  // as pagmo's own evaluators: one per individual
    return fitness;
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }
  std::string get_name() const { return "felis journalled thread bfe"; }
  template <typename Archive>
  void serialize(Archive&, unsigned) {}
};

}  // namespace felis::optimize::detail

PAGMO_S11N_PROBLEM_EXPORT(felis::optimize::detail::ObjectiveProblem)
PAGMO_S11N_BFE_EXPORT(felis::optimize::detail::JournalledThreadBfe)

namespace felis::optimize {
namespace {

constexpr const char* kCheckpointMagic = "felis-optimize-nsga2-checkpoint-2";

// Everything a resume must agree with (generations and threads may change).
std::string run_signature(const Nsga2Settings& s, const std::vector<FreeParameter>& parameters,
                          const Objective& objective, const std::string& extra) {
  std::ostringstream text;
  text << "algorithm nsga2\npopulation " << s.population << "\nseed " << s.seed << "\ncrossover "
       << format_number(s.crossover_probability) << " "
       << format_number(s.crossover_distribution_index) << "\nmutation "
       << format_number(s.mutation_probability) << " "
       << format_number(s.mutation_distribution_index) << "\n";
  if (s.initial_spread > 0.0) text << "initial_spread " << format_number(s.initial_spread) << "\n";
  for (const FreeParameter& p : parameters) {
    text << "parameter " << p.name << " " << format_number(p.lower) << " "
         << format_number(p.upper);
    if (s.initial_spread > 0.0) text << " " << format_number(p.value);
    text << "\n";
  }
  text << objective_signature(objective) << extra;
  return text.str();
}

// The initial decision vectors of Nsga2Settings::initial_spread > 0: the start values first, then
// values scattered around them, deterministic in the seed.
std::vector<pagmo::vector_double> initial_around_values(const Nsga2Settings& s,
                                                        const std::vector<FreeParameter>& params) {
  std::mt19937_64 random(s.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<pagmo::vector_double> xs;
  for (unsigned i = 0; i < s.population; ++i) {
    pagmo::vector_double x;
    for (const FreeParameter& p : params) {
      const double offset = i == 0 ? 0.0 : s.initial_spread * (p.upper - p.lower) * unit(random);
      x.push_back(std::clamp(p.value + offset, p.lower, p.upper));
    }
    xs.push_back(std::move(x));
  }
  return xs;
}

// The values of every member of the population, in population order.
std::vector<Evaluation> population_values(const pagmo::population& population,
                                          const detail::EvaluationStore& store) {
  std::vector<Evaluation> values;
  for (const auto& x : population.get_x()) values.push_back(store.at(x));
  return values;
}

// What the progress line shows: the lowest value of each objective over the population, and
// the measures of the member with the lowest first objective.
Evaluation best_for_progress(const std::vector<Evaluation>& values, std::size_t objectives) {
  const std::size_t leader = order_by_first_objective(values).front();
  Evaluation best = values[leader];
  for (const Evaluation& v : values) {
    for (std::size_t k = 0; k < objectives; ++k) best[k] = std::min(best[k], v[k]);
  }
  return best;
}

}  // namespace

std::vector<std::size_t> members_at_least_as_fast(const std::vector<std::size_t>& front,
                                                  const std::vector<Evaluation>& values,
                                                  const std::vector<std::string>& value_names,
                                                  double min_speed) {
  const std::string suffix = ".steady_speed";
  std::vector<std::size_t> speed_columns;
  for (std::size_t k = 0; k < value_names.size(); ++k) {
    const std::string& name = value_names[k];
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      speed_columns.push_back(k);
  }
  if (speed_columns.empty()) return front;
  std::vector<std::size_t> members;
  for (std::size_t i : front) {
    bool fast_enough = true;
    for (std::size_t k : speed_columns) fast_enough = fast_enough && values[i][k] >= min_speed;
    if (fast_enough) members.push_back(i);
  }
  return members;
}

std::string settings_problem(const Nsga2Settings& s, const std::vector<FreeParameter>& parameters) {
  if (s.population < 8 || s.population % 4 != 0) {
    const unsigned lower = std::max(8u, s.population / 4 * 4);
    const unsigned upper = std::max(8u, (s.population + 3) / 4 * 4);
    std::string hint = lower == upper ? std::to_string(lower)
                                      : std::to_string(lower) + " or " + std::to_string(upper);
    return "population must be a multiple of 4 and at least 8 (NSGA-II selects parents in "
           "tournaments over groups of 4), got " +
           std::to_string(s.population) + ": use " + hint;
  }
  if (!(s.crossover_probability >= 0.0 && s.crossover_probability < 1.0)) {
    return "crossover probability must be in [0, 1) (1 itself is refused by pagmo), got " +
           format_number(s.crossover_probability);
  }
  if (!(s.mutation_probability >= 0.0 && s.mutation_probability <= 1.0)) {
    return "mutation probability must be in [0, 1], got " + format_number(s.mutation_probability);
  }
  if (!(s.crossover_distribution_index >= 1.0 && s.crossover_distribution_index < 100.0)) {
    return "crossover distribution index must be in [1, 100), got " +
           format_number(s.crossover_distribution_index);
  }
  if (!(s.mutation_distribution_index >= 1.0 && s.mutation_distribution_index < 100.0)) {
    return "mutation distribution index must be in [1, 100), got " +
           format_number(s.mutation_distribution_index);
  }
  if (parameters.empty()) return "the parameter set has no free parameter (none has a range)";
  for (const FreeParameter& p : parameters) {
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper)) {
      return "parameter " + p.name + ": range [" + format_number(p.lower) + ", " +
             format_number(p.upper) + "] is empty";
    }
  }
  return "";
}

OptimizationResult run_nsga2(const Objective& objective,
                             const std::vector<FreeParameter>& parameters,
                             const Nsga2Settings& settings, const RunOptions& options) {
  if (const std::string problem = settings_problem(settings, parameters); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  if (objective.dimension() != parameters.size()) {
    throw std::invalid_argument("objective dimension " + std::to_string(objective.dimension()) +
                                " differs from the " + std::to_string(parameters.size()) +
                                " free parameters");
  }
  const std::size_t objective_count = objective.objective_count();
  if (objective_count < 2) {
    throw std::invalid_argument("NSGA-II needs at least two objectives, the objective has " +
                                std::to_string(objective_count) + ": use algorithm: cmaes");
  }
  SearchRunSetup run(options, settings.threads, parameters, objective);
  const std::string signature = run_signature(settings, parameters, objective, options.signature);
  detail::EvaluationStore store;
  const detail::JournalledThreadBfe batch_evaluator{&run.evaluator, &run.journal, &run.computed,
                                                    &store};
  ProgressReporter progress(options, run.files, settings.generations, run.value_names,
                            objective_count, run.computed);

  auto finish_generation = [&](unsigned generation, const pagmo::nsga2& algorithm,
                               const pagmo::population& population) {
    store.keep_only(population.get_x());
    const std::vector<Evaluation> values = population_values(population, store);
    std::vector<std::vector<double>> f;
    for (const auto& fitness : population.get_f()) f.push_back(fitness);
    write_file_atomically(run.files.generations / generation_file_name(generation),
                          format_population_csv(run.names, run.value_names, population.get_x(),
                                                values, nondominated_ranks(f)));
    const unsigned long long done =
        static_cast<unsigned long long>(generation + 1) * settings.population;
    const unsigned long long remaining =
        static_cast<unsigned long long>(settings.generations -
                                        std::min(generation, settings.generations)) *
        settings.population;
    progress.generation_done(generation, done, remaining,
                             best_for_progress(values, objective_count));
    detail::save_checkpoint(run.files.checkpoint, kCheckpointMagic, signature, [&](auto& archive) {
      archive << generation << algorithm << population << store;
    });
    run.journal.clear();  // every evaluation of this generation is now in the checkpoint
  };

  pagmo::nsga2 algorithm;
  pagmo::population population;
  unsigned generation = 0;
  if (run.resuming) {
    detail::load_checkpoint(run.files.checkpoint, kCheckpointMagic, signature, [&](auto& archive) {
      archive >> generation >> algorithm >> population >> store;
    });
    population.get_problem().extract<detail::ObjectiveProblem>()->objective = &objective;
    progress.keep_rows_up_to(generation);
    progress.note("resumed from " + run.files.checkpoint.string() + " after generation " +
                  std::to_string(generation) + " (" + std::to_string(run.journal.size()) +
                  " evaluations of the next one recorded)");
  } else {
    progress.note("starting: NSGA-II, population " + std::to_string(settings.population) + ", " +
                  std::to_string(settings.generations) + " generations, seed " +
                  std::to_string(settings.seed) + ", " + std::to_string(parameters.size()) +
                  " free parameters, " + std::to_string(objective_count) + " objectives, " +
                  run.evaluator.description() +
                  (run.journal.size() ? ", " + std::to_string(run.journal.size()) +
                                            " evaluations recorded before a kill"
                                      : std::string()));
    progress.clear_rows();
    detail::ObjectiveProblem udp;
    udp.objective = &objective;
    udp.objectives = objective_count;
    for (const FreeParameter& p : parameters) {
      udp.lower.push_back(p.lower);
      udp.upper.push_back(p.upper);
    }
    if (settings.initial_spread > 0.0) {
      const pagmo::problem problem(udp);
      const std::vector<pagmo::vector_double> xs = initial_around_values(settings, parameters);
      pagmo::vector_double flat;
      for (const auto& x : xs) flat.insert(flat.end(), x.begin(), x.end());
      const pagmo::vector_double f = pagmo::bfe(batch_evaluator)(problem, flat);
      population = pagmo::population(problem, 0u, settings.seed);
      const auto n = static_cast<std::ptrdiff_t>(objective_count);
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const auto first = f.begin() + static_cast<std::ptrdiff_t>(i) * n;
        population.push_back(xs[i], pagmo::vector_double(first, first + n));
      }
    } else {
      population = pagmo::population(pagmo::problem(udp), pagmo::bfe(batch_evaluator),
                                     settings.population, settings.seed);
    }
    algorithm = pagmo::nsga2(1u, settings.crossover_probability,
                             settings.crossover_distribution_index, settings.mutation_probability,
                             settings.mutation_distribution_index, settings.seed + 1u);
    algorithm.set_bfe(pagmo::bfe(batch_evaluator));
    finish_generation(0, algorithm, population);
  }
  algorithm.set_bfe(pagmo::bfe(batch_evaluator));  // the loaded one has no pointers

  while (generation < settings.generations) {
    population = algorithm.evolve(population);
    ++generation;
    finish_generation(generation, algorithm, population);
  }

  OptimizationResult result;
  result.x = population.get_x();
  result.values = population_values(population, store);
  result.objectives = objective_count;
  const std::vector<std::vector<double>> f = result.objective_vectors();
  result.rank = nondominated_ranks(f);
  result.pareto = pareto_indices(f);
  std::vector<std::size_t> candidates = result.pareto;
  if (settings.compromise_min_steady_speed) {
    const double min_speed = *settings.compromise_min_steady_speed;
    candidates = members_at_least_as_fast(result.pareto, result.values, run.value_names, min_speed);
    const std::string speed = format_number(min_speed);
    if (candidates.empty()) {
      progress.note("no front member reaches a steady speed of " + speed +
                    " m/s in every scenario: the compromise is chosen from the whole front");
      candidates = result.pareto;
    } else {
      progress.note(std::to_string(candidates.size()) + " of " +
                    std::to_string(result.pareto.size()) +
                    " front members reach a steady speed of " + speed +
                    " m/s in every scenario: the compromise is chosen among them");
    }
  }
  result.compromise = compromise_index(f, candidates);
  result.best_x = result.x[result.compromise];
  result.best_values = result.values[result.compromise];
  result.generations_done = generation;
  result.evaluations = run.computed.load();
  result.seconds = progress.seconds();
  write_file_atomically(run.files.pareto,
                        format_population_csv(run.names, run.value_names, result.x, result.values,
                                              result.rank, result.pareto));
  progress.note("done: " + std::to_string(result.pareto.size()) + " solutions on the front, " +
                std::to_string(result.evaluations) + " evaluations in " +
                format_duration(result.seconds) + " -> " + run.files.pareto.string());
  return result;
}

}  // namespace felis::optimize
