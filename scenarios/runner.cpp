#include "scenarios/runner.hpp"

#include "engine/sim/recording.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/summary_writer.hpp"

namespace felis::scenarios {

sim::EpisodeResult run_scenario(const ScenarioSpec& spec, const RunOptions& options) {
  std::unique_ptr<sim::Controller> controller = make_controller(spec);
  sim::EpisodeResult result = sim::run_episode(spec.episode, *controller);
  std::filesystem::create_directories(options.out_dir);
  if (spec.output.timeseries) result.recording.write_csv(options.out_dir / "timeseries.csv");
  if (spec.output.summary)
    sim::write_file_atomically(options.out_dir / "summary.yaml",
                               format_summary(spec.name, result.summary));
  return result;
}

}  // namespace felis::scenarios
