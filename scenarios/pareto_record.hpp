// Reading a committed optimisation record (`felis optimize` output) for Fig. 4: which generation
// CSVs exist, their objective values, and each generation's Pareto front.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace felis::scenarios {

// One individual's objectives (eqs 28, 29; both minimised).
struct Objectives {
  double F1 = 0.0;
  double F2 = 0.0;
};

struct GenerationFile {
  int generation = 0;         // NNNN of gen_NNNN.csv
  std::filesystem::path csv;  // the file, columns include F1 and F2
};

struct OptimizationRecord {
  std::filesystem::path run_dir;            // the folder holding generations/
  std::vector<GenerationFile> generations;  // sorted by generation number
};

// Finds `generations/gen_NNNN.csv` files: in `dir/generations/` if it exists, else in each
// `dir/<run>/generations/`, taking the run with the most generations (ties: the alphabetically
// first run folder, so the choice is deterministic). Returns nothing and sets *why (when given)
// to a sentence naming what was looked for when no generation file exists.
std::optional<OptimizationRecord> find_optimization_record(const std::filesystem::path& dir,
                                                           std::string* why = nullptr);

// The F1 and F2 columns of a CSV with a header row (other columns ignored). Throws
// std::runtime_error naming the file if it cannot be read or lacks either column.
std::vector<Objectives> read_objectives(const std::filesystem::path& csv);

// The non-dominated subset (minimisation of both): the points no other point dominates (<= in
// both objectives and < in one), by optimize::pareto_indices. Sorted by F1, then F2; equal points
// are all kept (neither dominates the other), as the optimiser ranks them.
std::vector<Objectives> pareto_front(std::vector<Objectives> points);

// Fig. 4 of one record: the fronts of `count` generations (evenly_spaced_indices over the
// record's files) written to data_dir/pareto_gen_NNNN.csv (columns F1,F2), plotted into `png`
// (gnuplot script beside it). E.g. after `felis optimize`:
//   write_pareto_figure(*find_optimization_record(out_dir), 5, out_dir, out_dir / "pareto.png");
struct ParetoFigure {
  std::vector<int> generations;                 // the generations drawn, ascending
  std::vector<std::vector<Objectives>> fronts;  // each one's front, sorted by F1
};
ParetoFigure write_pareto_figure(const OptimizationRecord& record, int count,
                                 const std::filesystem::path& data_dir,
                                 const std::filesystem::path& png);

// `count` indices spread evenly over 0 .. available-1, always including the first and the last
// (fewer if there are fewer available), ascending and distinct.
std::vector<std::size_t> evenly_spaced_indices(std::size_t available, int count);

}  // namespace felis::scenarios
