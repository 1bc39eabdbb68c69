#include "scenarios/scenario_loader.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "engine/neural/gait_presets.hpp"
#include "engine/neural/phase_shaping.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"
#include "scenarios/model_loader.hpp"
#include "scenarios/muscle_loader.hpp"
#include "scenarios/parameter_file.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;

void read_cpg(MapReader cpg, ScenarioSpec& spec) {
  CpgInputSpec& in = spec.controller.cpg;
  in.gait = cpg.choice("gait", {"walk", "trot", "pace", "bound"});
  in.period = cpg.number_in("period", 0.0, Range::closed(0.0, 10.0));
  in.drive = cpg.number_in("drive", in.drive, Range::above(0.0));
  in.coupling_gain = cpg.number_in("coupling_gain", in.coupling_gain, Range::closed(0.0, 2.0));
  in.feedback_gain = cpg.number_in("feedback_gain", in.feedback_gain, Range::closed(0.0, 5.0));
  in.stance_fraction =
      cpg.number_in("stance_fraction", in.stance_fraction, Range{0.0, 1.0, false, false});

  sim::ReflexCpgSpec& r = spec.controller.reflex;
  const ParameterFile params = load_parameter_file(spec.controller.params_file);
  r.reflex = params.params;
  neural::MatsuokaParams neuron;
  neuron.c = in.drive;
  r.rhythm = neural::gait_network_spec(*neural::gait_from_name(in.gait), neuron, 1.0,
                                       in.coupling_gain, 0.0);
  if (in.stance_fraction != 0.5) {
    // Before the period: the bias changes the cycle's length, the time scale then restores it.
    if (!neural::matsuoka_oscillates(neuron))
      cpg.fail("stance_fraction", "the RG neurons do not oscillate");
    try {
      r.rhythm.extensor_bias = neural::extensor_bias_for_fraction(r.rhythm, in.stance_fraction);
    } catch (const std::runtime_error& e) {
      cpg.fail("stance_fraction", e.what());
    }
  }
  if (in.period > 0.0) {
    if (!neural::matsuoka_oscillates(neuron)) cpg.fail("period", "the RG neurons do not oscillate");
    r.rhythm.time_scale = neural::time_scale_for_period(r.rhythm, in.period);
  }
  r.rhythm.feedback_gain = in.feedback_gain;
  r.body_weight = spec.episode.model.total_mass() * spec.episode.world.gravity;
  spec.episode.target_phase = neural::gait_phase_lags(*neural::gait_from_name(in.gait));
  spec.episode.has_target_phase = true;
}

void read_controller(MapReader c, ScenarioSpec& spec) {
  ControllerSpec& out = spec.controller;
  out.type = c.choice("type", {"posture", "none", "muscle_stand", "reflex"});
  if (out.type == "posture") {
    out.posture.kp = c.numbers<3>("kp", out.posture.kp);
    out.posture.kd = c.numbers<3>("kd", out.posture.kd);
    for (int k = 0; k < 3; ++k)
      if (out.posture.kp[k] < 0 || out.posture.kd[k] < 0) c.fail("kp", "expected gains >= 0");
  }
  if ((out.type == "muscle_stand" || out.type == "reflex") && !spec.muscles)
    c.fail("type", "controller '" + out.type + "' needs a model with a `muscles` block");
  if (out.type == "muscle_stand") {
    sim::MuscleStandGains& g = out.muscle_stand;
    g.supporter_baseline =
        c.number_in("supporter_baseline", g.supporter_baseline, Range::closed(0, 1));
    g.other_baseline = c.number_in("other_baseline", g.other_baseline, Range::closed(0, 1));
    g.force_feedback =
        c.number_in("force_feedback", g.force_feedback, Range{0.0, 1.0, true, false});
    g.stretch = c.number_in("stretch", g.stretch, Range::at_least(0));
    g.stretch_velocity = c.number_in("stretch_velocity", g.stretch_velocity, Range::at_least(0));
  }
  if (out.type == "reflex") {
    out.params_file = c.path("params");
    read_cpg(c.map("cpg"), spec);
  }
}

// How eqs 28-33 are read and weighted (docs/model.md, "Fitness"); defaults as FitnessOptions.
void read_fitness(MapReader f, sim::EpisodeSpec& ep) {
  sim::FitnessOptions& o = ep.fitness;
  const std::string rule =
      f.choice("distance_rule", "error_above_threshold",
               {"error_above_threshold", "travelled_below_threshold", "printed"});
  o.distance_rule = rule == "printed" ? sim::DistancePenaltyRule::printed
                    : rule == "travelled_below_threshold"
                        ? sim::DistancePenaltyRule::travelled_below_threshold
                        : sim::DistancePenaltyRule::error_above_threshold;
  const std::string osc =
      f.choice("oscillation", "abs_sum", {"abs_sum", "square_sum", "signed_sum"});
  o.oscillation = osc == "square_sum"   ? sim::OscillationMeasure::square_sum
                  : osc == "signed_sum" ? sim::OscillationMeasure::signed_sum
                                        : sim::OscillationMeasure::abs_sum;
  o.stimulation =
      f.choice("stimulation", "sample_sum", {"sample_sum", "time_integral"}) == "time_integral"
          ? sim::StimulationMeasure::time_integral
          : sim::StimulationMeasure::sample_sum;
  o.fall_factor = f.choice("fall_factor", "printed", {"printed", "time_lost"}) == "time_lost"
                      ? sim::FallFactor::time_lost
                      : sim::FallFactor::printed;
  o.distance_threshold =
      f.number_in("distance_threshold", o.distance_threshold, Range::at_least(0));
  o.distance_penalty_gain =
      f.number_in("distance_penalty_gain", o.distance_penalty_gain, Range::at_least(0));
  o.oscillation_penalty =
      f.number_in("oscillation_penalty", o.oscillation_penalty, Range::at_least(0));
  o.fall_gain = f.number_in("fall_gain", o.fall_gain, Range::at_least(0));
  o.scale_desired_distance = f.boolean("scale_desired_distance", o.scale_desired_distance);
  ep.desired_distance = f.number_in("desired_distance", ep.desired_distance, Range::at_least(0));
  o.phase_gain = f.number_in("phase_gain", o.phase_gain, Range::at_least(0));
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
  out.width = o.integer_in("width", out.width, Range::closed(16, 3840));
  out.height = o.integer_in("height", out.height, Range::closed(16, 2160));
  out.snapshot_rows = o.integer_in("snapshot_rows", out.snapshot_rows, Range::closed(1, 16));
  out.snapshot_downsample =
      o.integer_in("snapshot_downsample", out.snapshot_downsample, Range::closed(1, 8));
}

}  // namespace

std::string read_scenario_name(MapReader& root) {
  const std::string name = root.string("name");
  if (name.empty() || name.find('/') != std::string::npos)
    root.fail("name", "expected a non-empty name without '/' (it names the output folder)");
  return name;
}

std::filesystem::path run_output_dir(const std::string& out, const std::string& name) {
  return out.empty() ? std::filesystem::path("results/runs") / name : std::filesystem::path(out);
}

ScenarioSpec load_scenario(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides) {
  config::Document doc = config::Document::load(file);
  // `--set model.torso.mass=4.4` edits the model file the scenario names, not the scenario.
  const config::OverrideSplit split = config::split_overrides(overrides, "model");
  config::apply_overrides(doc, split.own);
  MapReader root = doc.root();
  ScenarioSpec spec;
  spec.file = file;
  root.choice("kind", "cat", {"cat"});
  spec.name = read_scenario_name(root);
  spec.model_file = root.path("model");
  ModelFile model = load_model_file(spec.model_file, split.nested);
  spec.episode.model = model.body;
  spec.muscles = std::move(model.muscles);

  sim::EpisodeSpec& ep = spec.episode;
  ep.duration = root.number_in("duration", 5.0, Range::above(0.0));
  ep.world.timestep = root.number_in("timestep", 0.001, Range{0.0, 0.01, false, true});
  ep.record_every = root.integer_in("record_every", 5, Range::at_least(1));
  if (ep.duration < ep.world.timestep)
    root.fail("duration", "expected a duration of at least one timestep");
  ep.measure_from =
      root.number_in("measure_from", std::min(1.0, 0.5 * ep.duration), Range::at_least(0.0));
  ep.min_swing = root.number_in("min_swing", 0.06, Range::at_least(0.0));

  MapReader terrain = root.optional_map("terrain");
  ep.world.friction = terrain.number_in("friction", 0.9, Range::above(0.0));
  ep.world.slope = terrain.number_in("slope_deg", 0.0, Range::closed(-30, 30)) * M_PI / 180.0;

  MapReader physics = root.optional_map("physics");
  ep.world.gravity = physics.number_in("gravity", 9.81, Range::at_least(0.0));
  ep.world.solver_iterations = physics.integer_in("solver_iterations", 10, Range::closed(1, 200));
  ep.world.solver_residual_threshold =
      physics.number_in("solver_residual_threshold", 0.0, Range::at_least(0.0));
  ep.world.linear_damping = physics.number_in("linear_damping", 0.0, Range::at_least(0.0));
  ep.world.angular_damping = physics.number_in("angular_damping", 0.0, Range::at_least(0.0));

  MapReader start = root.optional_map("start");
  ep.world.drop_height = start.number_in("drop_height", 0.0, Range::closed(0.0, 1.0));
  if (start.has("velocity")) {
    ep.world.start_velocity = start.numbers<3>("velocity");
    for (double v : ep.world.start_velocity)
      if (!(std::abs(v) <= 5.0)) start.fail("velocity", "expected [vx, vy, vz] within +-5 m/s");
  }

  read_controller(root.map("controller"), spec);
  read_fitness(root.optional_map("fitness"), ep);
  read_output(root.optional_map("output"), spec.output);
  root.finish();
  return spec;
}

}  // namespace felis::scenarios
