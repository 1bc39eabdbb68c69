// The one file of felis that includes pagmo (its headers take seconds to compile).
#include "engine/optimize/nsga2_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/optimize/evaluation_journal.hpp"
#include "engine/optimize/output_files.hpp"
#include "engine/optimize/parallel_evaluator.hpp"
#include "engine/optimize/pareto_front.hpp"

namespace felis::optimize::detail {

// A non-finite objective (e.g. a simulation that blew up) ranks behind every finite one.
inline std::array<double, 2> finite_or_worst(const std::array<double, 2>& f) {
  constexpr double worst = std::numeric_limits<double>::max();
  return {std::isfinite(f[0]) ? f[0] : worst, std::isfinite(f[1]) ? f[1] : worst};
}

// The default batch evaluator: a ParallelEvaluator's threads on this process.
class ThreadBatchEvaluator final : public BatchEvaluator {
 public:
  explicit ThreadBatchEvaluator(unsigned threads) : evaluator_(threads) {}
  void evaluate(const Objective& objective, const std::vector<std::vector<double>>& xs,
                const ResultSink& done) override {
    evaluator_.run(xs.size(), [&](std::size_t i) { done(i, objective.evaluate(xs[i])); });
  }
  std::string description() const override {
    return "threads " + std::to_string(evaluator_.threads());
  }

 private:
  ParallelEvaluator evaluator_;
};

// The pagmo user-defined problem: our Objective behind pagmo's interface. Only the bounds are
// serialised; the objective pointer is re-attached after a checkpoint is loaded.
struct ObjectiveProblem {
  const Objective* objective = nullptr;
  pagmo::vector_double lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const std::array<double, 2> f = finite_or_worst(objective->evaluate(x));
    return {f[0], f[1]};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
  // Objective::evaluate is thread-safe, so one problem object serves every thread.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  std::string get_name() const { return "felis objective"; }
  template <typename Archive>
  void serialize(Archive& archive, unsigned) {
    pagmo::detail::archive(archive, lower, upper);
  }
};

// The batch fitness evaluator: a BatchEvaluator (threads or MPI), results by index; evaluations
// already in the journal (a generation interrupted by a kill) are answered from it. Not
// serialised (the pointers are set again after a load). The name predates the MPI evaluator and
// is kept: pagmo stores it in checkpoint.bin.
struct JournalledThreadBfe {
  BatchEvaluator* evaluator = nullptr;
  EvaluationJournal* journal = nullptr;
  std::atomic<unsigned long long>* computed = nullptr;

  pagmo::vector_double operator()(const pagmo::problem& problem,
                                  const pagmo::vector_double& batch) const {
    const std::size_t dimension = problem.get_nx();
    const std::size_t count = batch.size() / dimension;
    pagmo::vector_double fitness(count * 2);
    std::vector<std::vector<double>> pending_x;
    std::vector<std::size_t> pending_index;
    for (std::size_t i = 0; i < count; ++i) {
      std::vector<double> x(batch.begin() + static_cast<std::ptrdiff_t>(i * dimension),
                            batch.begin() + static_cast<std::ptrdiff_t>((i + 1) * dimension));
      if (const auto recorded = journal->find(x)) {
        fitness[i * 2] = (*recorded)[0];
        fitness[i * 2 + 1] = (*recorded)[1];
      } else {
        pending_x.push_back(std::move(x));
        pending_index.push_back(i);
      }
    }
    const Objective& objective = *problem.extract<ObjectiveProblem>()->objective;
    evaluator->evaluate(objective, pending_x, [&](std::size_t k, const std::array<double, 2>& raw) {
      const std::array<double, 2> f = finite_or_worst(raw);
      journal->append(pending_x[k], f);
      computed->fetch_add(1);
      fitness[pending_index[k] * 2] = f[0];
      fitness[pending_index[k] * 2 + 1] = f[1];
    });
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

BatchEvaluator::~BatchEvaluator() = default;

namespace {

constexpr const char* kCheckpointMagic = "felis-optimize-checkpoint-1";

struct RunFiles {
  std::filesystem::path checkpoint, journal, generations, pareto, log;
  explicit RunFiles(const std::filesystem::path& out)
      : checkpoint(out / "checkpoint.bin"),
        journal(out / "evaluations.journal"),
        generations(out / "generations"),
        pareto(out / "pareto.csv"),
        log(out / "optimize.log") {}
};

// Everything a resume must agree with (generations and threads may change).
std::string run_signature(const Nsga2Settings& s, const std::vector<FreeParameter>& parameters,
                          const std::string& extra) {
  std::ostringstream text;
  text << "population " << s.population << "\nseed " << s.seed << "\ncrossover "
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
  text << extra;
  return text.str();
}

// The initial decision vectors of Nsga2Settings::initial_spread > 0: the file's values first, then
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

std::vector<std::array<double, 2>> objective_pairs(const pagmo::population& population) {
  std::vector<std::array<double, 2>> f;
  for (const pagmo::vector_double& fitness : population.get_f())
    f.push_back({fitness[0], fitness[1]});
  return f;
}

void save_checkpoint(const RunFiles& files, const std::string& signature, unsigned generation,
                     const pagmo::nsga2& algorithm, const pagmo::population& population) {
  std::ostringstream buffer;
  {
    boost::archive::binary_oarchive archive(buffer);
    const std::string magic = kCheckpointMagic;
    archive << magic << signature << generation << algorithm << population;
  }
  write_file_atomically(files.checkpoint, buffer.str());
}

void load_checkpoint(const RunFiles& files, const std::string& signature, unsigned& generation,
                     pagmo::nsga2& algorithm, pagmo::population& population) {
  std::ifstream in(files.checkpoint, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  std::istringstream buffer(content.str());
  std::string magic, stored_signature;
  try {
    boost::archive::binary_iarchive archive(buffer);
    archive >> magic;
    if (magic != kCheckpointMagic) throw std::runtime_error("not a felis checkpoint");
    archive >> stored_signature;
    if (stored_signature != signature) {
      throw std::invalid_argument(
          "cannot resume: " + files.checkpoint.string() +
          " was made with different settings (population, seed, crossover, mutation, parameter "
          "set, scenarios or duration); run without --resume to start again");
    }
    archive >> generation >> algorithm >> population;
  } catch (const boost::archive::archive_exception& e) {
    throw std::runtime_error("cannot read checkpoint " + files.checkpoint.string() + ": " +
                             e.what());
  }
}

// Removes the files of an earlier run in the same folder (fresh start).
void remove_previous_run(const RunFiles& files) {
  std::filesystem::remove(files.checkpoint);
  std::filesystem::remove(files.journal);
  std::filesystem::remove(files.pareto);
  std::filesystem::remove(files.log);
  if (std::filesystem::is_directory(files.generations)) {
    for (const auto& entry : std::filesystem::directory_iterator(files.generations)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("gen_", 0) == 0) std::filesystem::remove(entry.path());
    }
  }
}

// Removes the temporary files of atomic writes that a kill (kill -9, an MPI job torn down) cut
// short: they are never read, but must not be mistaken for outputs.
void remove_torn_temporaries(const std::filesystem::path& out_dir, const RunFiles& files) {
  for (const std::filesystem::path& folder : {out_dir, files.generations}) {
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.is_regular_file() && entry.path().extension() == ".tmp")
        std::filesystem::remove(entry.path());
    }
  }
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long total = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60,
                total % 60);
  return buffer;
}

class ProgressReporter {
 public:
  ProgressReporter(const RunOptions& options, const RunFiles& files, unsigned generations,
                   unsigned population, const std::atomic<unsigned long long>& computed)
      : stream_(options.progress),
        log_(files.log, std::ios::app),
        generations_(generations),
        population_(population),
        computed_(computed),
        start_(std::chrono::steady_clock::now()) {}

  void note(const std::string& line) {
    log_ << line << "\n" << std::flush;
    if (stream_) *stream_ << "felis optimize: " << line << "\n" << std::flush;
  }

  void generation_done(unsigned generation, const std::vector<std::array<double, 2>>& f) {
    const double elapsed = seconds();
    const double rate = elapsed > 0.0 ? static_cast<double>(computed_.load()) / elapsed : 0.0;
    double best_f1 = f.front()[0], best_f2 = f.front()[1];
    for (const auto& pair : f) {
      best_f1 = std::min(best_f1, pair[0]);
      best_f2 = std::min(best_f2, pair[1]);
    }
    const double remaining =
        static_cast<double>(generations_ - std::min(generation, generations_)) * population_;
    char line[256];
    std::snprintf(line, sizeof line,
                  "generation %u/%u | %.1f evaluations/s | best F1 %.6g F2 %.6g | ETA %s",
                  generation, generations_, rate, best_f1, best_f2,
                  format_duration(rate > 0.0 ? remaining / rate : -1.0).c_str());
    note(line);
  }

  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::ostream* stream_;
  std::ofstream log_;
  unsigned generations_;
  unsigned population_;
  const std::atomic<unsigned long long>& computed_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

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
  const RunFiles files(options.out_dir);
  std::filesystem::create_directories(files.generations);
  const bool resuming = options.resume && std::filesystem::exists(files.checkpoint);
  remove_torn_temporaries(options.out_dir, files);
  if (!options.resume) remove_previous_run(files);

  const std::string signature = run_signature(settings, parameters, options.signature);
  std::vector<std::string> names;
  for (const FreeParameter& p : parameters) names.push_back(p.name);

  detail::ThreadBatchEvaluator thread_evaluator(settings.threads);
  BatchEvaluator& evaluator = options.evaluator ? *options.evaluator : thread_evaluator;
  EvaluationJournal journal(files.journal, parameters.size(), options.resume);
  std::atomic<unsigned long long> computed{0};
  const detail::JournalledThreadBfe batch_evaluator{&evaluator, &journal, &computed};
  ProgressReporter progress(options, files, settings.generations, settings.population, computed);

  auto finish_generation = [&](unsigned generation, const pagmo::nsga2& algorithm,
                               const pagmo::population& population) {
    const auto f = objective_pairs(population);
    write_file_atomically(
        files.generations / generation_file_name(generation),
        format_population_csv(names, population.get_x(), f, nondominated_ranks(f)));
    save_checkpoint(files, signature, generation, algorithm, population);
    journal.clear();  // every evaluation of this generation is now in the checkpoint
    progress.generation_done(generation, f);
  };

  pagmo::nsga2 algorithm;
  pagmo::population population;
  unsigned generation = 0;
  if (resuming) {
    load_checkpoint(files, signature, generation, algorithm, population);
    population.get_problem().extract<detail::ObjectiveProblem>()->objective = &objective;
    progress.note("resumed from " + files.checkpoint.string() + " after generation " +
                  std::to_string(generation) + " (" + std::to_string(journal.size()) +
                  " evaluations of the next one recorded)");
  } else {
    progress.note("starting: population " + std::to_string(settings.population) + ", " +
                  std::to_string(settings.generations) + " generations, seed " +
                  std::to_string(settings.seed) + ", " + std::to_string(parameters.size()) +
                  " free parameters, " + evaluator.description() +
                  (journal.size() ? ", " + std::to_string(journal.size()) +
                                        " evaluations recorded before a kill"
                                  : std::string()));
    detail::ObjectiveProblem udp;
    udp.objective = &objective;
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
      for (std::size_t i = 0; i < xs.size(); ++i)
        population.push_back(xs[i], pagmo::vector_double(f.begin() + 2 * i, f.begin() + 2 * i + 2));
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
  result.f = objective_pairs(population);
  result.rank = nondominated_ranks(result.f);
  result.pareto = pareto_indices(result.f);
  result.compromise = compromise_index(result.f, result.pareto);
  result.generations_done = generation;
  result.evaluations = computed.load();
  result.seconds = progress.seconds();
  write_file_atomically(
      files.pareto, format_population_csv(names, result.x, result.f, result.rank, result.pareto));
  progress.note("done: " + std::to_string(result.pareto.size()) + " solutions on the front, " +
                std::to_string(result.evaluations) + " evaluations in " +
                format_duration(result.seconds) + " -> " + files.pareto.string());
  return result;
}

}  // namespace felis::optimize
