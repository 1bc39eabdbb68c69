// `felis run`: one scenario, its outputs written into a folder.
#pragma once

#include <filesystem>

#include "engine/sim/episode.hpp"
#include "scenarios/scenario_spec.hpp"

namespace felis::scenarios {

struct RunOptions {
  std::filesystem::path out_dir;  // where the outputs go (created)
  bool render = true;             // false: --no-render (no snapshots, video)
  bool progress = true;           // progress lines on stderr
};

// Runs the episode, then writes timeseries.csv, summary.yaml and whatever else the scenario's
// output section asks for. Files are written only after the episode succeeded, each atomically.
sim::EpisodeResult run_scenario(const ScenarioSpec& spec, const RunOptions& options);

// The files of a finished episode that need no renderer: timeseries.csv, summary.yaml and the
// gnuplot figures, as the scenario's output section asks (what run_scenario writes after the
// pictures). Creates out_dir. progress: print skipped plots on stderr.
void write_run_files(const ScenarioSpec& spec, const sim::EpisodeResult& result,
                     const std::filesystem::path& out_dir, bool progress);

}  // namespace felis::scenarios
