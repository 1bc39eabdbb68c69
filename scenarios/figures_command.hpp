// `felis figures`: the paper's Figs. 4-8 regenerated from the committed gait scenarios and the
// committed optimisation record, plus metrics.yaml with the numbers behind them. See
// docs/figures.md for what each figure shows and how `--check` compares metrics.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/figures_metrics.hpp"

namespace felis::scenarios {

struct FiguresOptions {
  std::filesystem::path out_dir = "results/figures";  // figures, data/, metrics.yaml; runs/ inside
  // The gait scenarios, one column of panels each, in this order (paper: normal, slow, fast).
  std::vector<std::filesystem::path> scenarios = {"configs/walk.yaml", "configs/slow.yaml",
                                                  "configs/trot.yaml"};
  std::vector<std::string> overrides;  // --set, applied to every scenario
  // Folder of the optimisation record (see find_optimization_record); default results/optimization.
  std::filesystem::path optimization = "results/optimization";
  int pareto_generations = 5;  // generations drawn in fig4, evenly spread, first and last included
  bool video = true;           // each gait run also writes runs/<name>/video.mp4; default on
  // Missing inputs (a scenario file, the optimisation record, PF columns) skip the figures that
  // need them instead of failing. Errors while making a figure always fail.
  bool skip_missing = false;
  bool progress = true;         // progress lines on stderr
  std::filesystem::path check;  // non-empty: compare metrics.yaml with this file
  MetricTolerance tolerance;    // used when `check` states none
};

struct FiguresReport {
  std::vector<std::filesystem::path> written;  // figures and metrics.yaml
  std::vector<std::string> skipped;            // "<figure>: <missing input>" (skip_missing)
  std::vector<std::string> failed;             // "<figure>: <reason>"
  std::vector<std::string> drift;              // metric differences beyond the tolerance
  bool ok() const { return failed.empty() && drift.empty(); }
};

// Runs the gait scenarios into out_dir/runs/<name>/ (timeseries, summary, snapshots, video),
// writes the figures' data (out_dir/data/), the figures, metrics.yaml, and checks it when asked.
// Every figure is attempted even if another fails. Throws only for a failure to write metrics.
FiguresReport make_figures(const FiguresOptions& options);

// make_figures, then the report on stderr (figures written, skipped, failed, metric drift).
// Returns the exit status: 0 all made (and metrics within tolerance), 1 otherwise.
int run_figures_command(const FiguresOptions& options);

// The figure files, in the order they are made.
const std::vector<std::string>& figure_names();

}  // namespace felis::scenarios
