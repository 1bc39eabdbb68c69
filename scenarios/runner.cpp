#include "scenarios/runner.hpp"

#include <cstdio>

#include "engine/sim/recording.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/run_outputs.hpp"
#include "scenarios/summary_writer.hpp"

namespace felis::scenarios {

sim::EpisodeResult run_scenario(const ScenarioSpec& spec, const RunOptions& options) {
  std::unique_ptr<sim::Controller> controller = make_controller(spec);
  // Pictures only when asked for and not --no-render: otherwise no renderer, no observer.
  std::unique_ptr<RunRenderer> pictures;
  if (options.render && (spec.output.snapshots || spec.output.video))
    pictures = std::make_unique<RunRenderer>(spec.output, options.out_dir, spec.episode.duration,
                                             spec.episode.world.timestep, options.progress);
  sim::EpisodeResult result = sim::run_episode(
      spec.episode, *controller, pictures ? pictures->observer() : sim::StepObserver{});
  if (pictures) pictures->finish();
  write_run_files(spec, result, options.out_dir, options.progress);
  return result;
}

void write_run_files(const ScenarioSpec& spec, const sim::EpisodeResult& result,
                     const std::filesystem::path& out_dir, bool progress) {
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path csv = out_dir / "timeseries.csv";
  if (spec.output.timeseries || spec.output.plots) result.recording.write_csv(csv);
  if (spec.output.summary)
    sim::write_file_atomically(out_dir / "summary.yaml", format_summary(spec.name, result.summary));
  if (spec.output.plots) {
    const PlotReport plots = write_run_plots(csv, out_dir, result.recording.columns());
    if (progress)
      for (const std::string& skipped : plots.skipped)
        std::fprintf(stderr, "felis run: plot skipped: %s\n", skipped.c_str());
  }
}

}  // namespace felis::scenarios
