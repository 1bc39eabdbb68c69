// What both search algorithms (NSGA-II, CMA-ES) share: where and how a run writes, its result,
// the run folder's files, journalled batch evaluation and the per-generation progress line and
// record. No pagmo here. Files written into RunOptions::out_dir: docs/optimize.md.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "engine/optimize/batch_evaluator.hpp"
#include "engine/optimize/evaluation_journal.hpp"
#include "engine/optimize/objective.hpp"

namespace felis::optimize {

/// Where and how a run writes.
struct RunOptions {
  std::filesystem::path out_dir;  ///< Output folder (created). Required.
  bool resume = false;            ///< Continue from out_dir/checkpoint.bin if there is one.
  std::ostream* progress =
      nullptr;  ///< One progress line per generation (e.g. &std::cerr); null = quiet.
  /// Describes the problem beyond the parameters (scenarios, duration, aggregate, ...). Stored in
  /// the checkpoint; a resume whose signature differs is refused. Default "".
  std::string signature;
  /// Evaluates the batches; null (default) = a thread evaluator of the settings' threads.
  /// Results never depend on the evaluator. Not owned.
  BatchEvaluator* evaluator = nullptr;
};

/// The final population, its front and the answer.
struct OptimizationResult {
  std::vector<std::vector<double>> x;  ///< Decision vectors, population order.
  std::vector<Evaluation> values;      ///< Objectives then measures of each individual.
  std::size_t objectives = 2;          ///< How many of each `values` are objectives.
  std::vector<std::size_t> rank;       ///< Non-domination rank (0 = Pareto front).
  std::vector<std::size_t> pareto;     ///< Rank-0 indices in lexicographic order.
  std::size_t compromise = 0;          ///< NSGA-II: index of the compromise solution.
  std::vector<double> best_x;          ///< The answer (best.yaml): NSGA-II's compromise,
  Evaluation best_values;              ///< CMA-ES's best evaluation of the whole run.
  unsigned generations_done = 0;       ///< Generations evolved in total (resumes included).
  unsigned long long evaluations = 0;  ///< Objective calls made by this process.
  double seconds = 0.0;                ///< Wall time of this process's run [s].

  /// The objectives (first `objectives` values) of every individual.
  std::vector<std::vector<double>> objective_vectors() const;
};

/// The files of a run folder.
struct RunFiles {
  std::filesystem::path checkpoint, journal, generations, pareto, log, progress;
  explicit RunFiles(const std::filesystem::path& out);
};

/// Creates the folder, removes the temporaries of atomic writes that a kill cut short, and, for
/// a fresh start (resume false), the files of an earlier run in the same folder.
void prepare_run_folder(const std::filesystem::path& out_dir, const RunFiles& files, bool resume);

/// The names of the free parameters, in order (the CSVs' first columns).
std::vector<std::string> parameter_names(const std::vector<FreeParameter>& parameters);
/// The objective's objective names, then its measure names (the CSVs' value columns).
std::vector<std::string> value_names(const Objective& objective);

/// What every search runner sets up the same way, in this order: the run folder (prepared as
/// prepare_run_folder says), whether a checkpoint is resumed, the CSV column names, the evaluator
/// (RunOptions::evaluator, or `threads` threads) and the evaluation journal. Not copyable:
/// `evaluator` may refer to `thread_evaluator`.
struct SearchRunSetup {
  SearchRunSetup(const RunOptions& options, unsigned threads,
                 const std::vector<FreeParameter>& parameters, const Objective& objective);
  SearchRunSetup(const SearchRunSetup&) = delete;
  SearchRunSetup& operator=(const SearchRunSetup&) = delete;

  const RunFiles files;
  const bool resuming;                         ///< options.resume and a checkpoint exists
  const std::vector<std::string> names;        ///< parameter_names(parameters)
  const std::vector<std::string> value_names;  ///< value_names(objective)
  ThreadBatchEvaluator thread_evaluator;
  BatchEvaluator& evaluator;
  EvaluationJournal journal;
  std::atomic<unsigned long long> computed{0};  ///< objective calls made by this process
};
/// "objective <name>" and "measure <name>" lines, for a run signature.
std::string objective_signature(const Objective& objective);

/// "h:mm:ss", or "?" for a negative or non-finite time.
std::string format_duration(double seconds);

/// The objective's values with non-finite objectives (a simulation that blew up) replaced by
/// the largest double, so that they rank behind every finite one. Measures are kept as they are.
Evaluation finite_or_worst(Evaluation values, std::size_t objective_count);

/// Evaluates every x through `evaluator`, answering from `journal` what it already holds (a
/// generation cut short by a kill) and recording every new result there. Adds the number of new
/// evaluations to `computed`. Results by index.
std::vector<Evaluation> evaluate_journalled(const Objective& objective, BatchEvaluator& evaluator,
                                            EvaluationJournal& journal,
                                            const std::vector<std::vector<double>>& xs,
                                            std::atomic<unsigned long long>& computed);

/// The generation's row order by the first objective (ties: by index): CMA-ES's ranking.
std::vector<std::size_t> order_by_first_objective(const std::vector<Evaluation>& values);

/// The per-generation progress: one line to the log (and the progress stream), and one row of
/// progress.csv (`generation,evaluations,<value names>` of the generation's best candidate;
/// deterministic: no timings, so that a resumed run writes the same bytes).
class ProgressReporter {
 public:
  ProgressReporter(const RunOptions& options, const RunFiles& files, unsigned generations,
                   std::vector<std::string> value_names, std::size_t objective_count,
                   const std::atomic<unsigned long long>& computed);

  /// A line to the log and the progress stream.
  void note(const std::string& line);
  /// On resume: keeps the progress.csv rows of generations <= last_generation (a kill may have
  /// come between a row and its checkpoint).
  void keep_rows_up_to(unsigned last_generation);
  /// On a start from generation 0 (also with --resume when no checkpoint was written yet): keeps
  /// only the header (a kill may have come after generation 0's row, before its checkpoint).
  void clear_rows();
  /// After generation `generation`: `evaluations` is the run's logical count so far (population
  /// sizes summed), `remaining` the evaluations still planned (for the ETA), `best` the values of
  /// the candidate to show, `extra` appended to the line (e.g. "restart 1, population 24").
  void generation_done(unsigned generation, unsigned long long evaluations,
                       unsigned long long remaining, const Evaluation& best,
                       const std::string& extra = "");
  double seconds() const;

 private:
  std::ostream* stream_;
  std::ofstream log_;
  std::filesystem::path progress_file_;
  unsigned generations_;
  std::vector<std::string> value_names_;
  std::size_t objective_count_;
  const std::atomic<unsigned long long>& computed_;
  double start_seconds_;
};

}  // namespace felis::optimize
