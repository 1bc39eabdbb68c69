#include "scenarios/scenario_loader.hpp"

#include <cmath>

#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"
#include "scenarios/model_loader.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;

void read_controller(MapReader c, ScenarioSpec& spec) {
  ControllerSpec& out = spec.controller;
  out.type = c.choice("type", {"posture", "none"});
  if (out.type == "posture") {
    out.posture.kp = c.numbers<3>("kp", out.posture.kp);
    out.posture.kd = c.numbers<3>("kd", out.posture.kd);
    for (int k = 0; k < 3; ++k)
      if (out.posture.kp[k] < 0 || out.posture.kd[k] < 0) c.fail("kp", "expected gains >= 0");
  }
}

void read_output(MapReader o, OutputSpec& out) {
  out.timeseries = o.boolean("timeseries", out.timeseries);
  out.summary = o.boolean("summary", out.summary);
  out.plots = o.boolean("plots", out.plots);
  out.snapshots = o.boolean("snapshots", out.snapshots);
  out.video = o.boolean("video", out.video);
  out.snapshot_count = o.integer_in("snapshot_count", out.snapshot_count, Range::closed(1, 64));
  out.video_fps = o.number_in("video_fps", out.video_fps, Range::closed(1, 240));
  out.camera = o.choice("camera", out.camera, {"side", "front", "oblique"});
}

}  // namespace

ScenarioSpec load_scenario(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides) {
  config::Document doc = config::Document::load(file);
  config::apply_overrides(doc, overrides);
  MapReader root = doc.root();
  ScenarioSpec spec;
  spec.file = file;
  root.choice("kind", "cat", {"cat"});
  spec.name = root.string("name");
  if (spec.name.empty() || spec.name.find('/') != std::string::npos)
    root.fail("name", "expected a non-empty name without '/' (it names the output folder)");
  spec.model_file = root.path("model");
  spec.episode.model = load_model(spec.model_file);

  sim::EpisodeSpec& ep = spec.episode;
  ep.duration = root.number_in("duration", 5.0, Range::above(0.0));
  ep.world.timestep = root.number_in("timestep", 0.001, Range{0.0, 0.01, false, true});
  ep.record_every = root.integer_in("record_every", 5, Range::at_least(1));
  if (ep.duration < ep.world.timestep)
    root.fail("duration", "expected a duration of at least one timestep");
  ep.measure_from =
      root.number_in("measure_from", std::min(1.0, 0.5 * ep.duration), Range::at_least(0.0));

  MapReader terrain = root.optional_map("terrain");
  ep.world.friction = terrain.number_in("friction", 0.9, Range::above(0.0));
  ep.world.slope = terrain.number_in("slope_deg", 0.0, Range::closed(-30, 30)) * M_PI / 180.0;

  MapReader physics = root.optional_map("physics");
  ep.world.gravity = physics.number_in("gravity", 9.81, Range::at_least(0.0));
  ep.world.solver_iterations = physics.integer_in("solver_iterations", 10, Range::closed(1, 200));
  ep.world.linear_damping = physics.number_in("linear_damping", 0.0, Range::at_least(0.0));
  ep.world.angular_damping = physics.number_in("angular_damping", 0.0, Range::at_least(0.0));

  MapReader start = root.optional_map("start");
  ep.world.drop_height = start.number_in("drop_height", 0.0, Range::closed(0.0, 1.0));

  read_controller(root.map("controller"), spec);
  read_output(root.optional_map("output"), spec.output);
  root.finish();
  return spec;
}

}  // namespace felis::scenarios
