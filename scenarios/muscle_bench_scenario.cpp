#include "scenarios/muscle_bench_scenario.hpp"

#include <cstdio>

#include "engine/common/number_text.hpp"
#include "engine/sim/recording.hpp"
#include "render/plots.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"
#include "scenarios/muscle_loader.hpp"
#include "scenarios/scenario_loader.hpp"
#include "scenarios/yaml_text.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;

std::string num(double v) { return number_text(v); }

}  // namespace

bool is_muscle_bench(const std::filesystem::path& file) {
  const config::Document doc = config::Document::load(file);
  MapReader root = doc.root();
  return root.has("kind") && root.string("kind") == "muscle";
}

MuscleBenchSpec load_muscle_bench(const std::filesystem::path& file,
                                  const std::vector<std::string>& overrides) {
  config::Document doc = config::Document::load(file);
  config::apply_overrides(doc, overrides);
  MapReader root = doc.root();
  MuscleBenchSpec spec;
  spec.file = file;
  root.choice("kind", {"muscle"});
  spec.name = read_scenario_name(root);
  spec.duration = root.number_in("duration", 1.0, Range::above(0.0));
  spec.timestep = root.number_in("timestep", 0.0005, Range{0.0, 0.01, false, true});
  spec.record_every = root.integer_in("record_every", 1, Range::at_least(1));
  MapReader m = root.map("muscle");
  spec.muscle = read_muscle_params(m);
  MapReader p = root.map("protocol");
  const std::string type = p.choice("type", {"isometric", "isokinetic"});
  muscle::BenchProtocol& pr = spec.protocol;
  pr.stimulation = p.number_in("stimulation", Range::closed(0.0, 1.0));
  pr.initial_activation = p.number_in("initial_activation", 0.01, Range::closed(0.01, 1.0));
  if (type == "isometric") {
    pr.type = muscle::BenchProtocol::isometric;
    pr.l_mtu = p.number_in("l_mtu", Range::above(0.0));
  } else {
    pr.type = muscle::BenchProtocol::isokinetic;
    pr.l_mtu_start = p.number_in("l_mtu_start", Range::above(0.0));
    pr.velocity = p.number("velocity");
    const double l_end = pr.l_mtu_start + pr.velocity * spec.duration;
    if (!(l_end > 0.0))
      p.fail("velocity", "expected the MTU to stay longer than 0 over the duration, it ends at " +
                             num(l_end) + " m");
  }
  spec.curves = root.optional_map("output").boolean("curves", true);
  root.finish();
  return spec;
}

muscle::BenchSample run_muscle_bench_scenario(const MuscleBenchSpec& spec,
                                              const std::filesystem::path& out_dir) {
  const std::vector<muscle::BenchSample> samples = muscle::run_muscle_bench(
      spec.muscle, spec.protocol, spec.duration, spec.timestep, spec.record_every);
  sim::Recording rec({"t", "stim", "act", "l_mtu", "l_ce", "v_ce", "force"});
  for (const muscle::BenchSample& s : samples)
    rec.append({s.t, s.stim, s.act, s.l_mtu, s.l_ce, s.v_ce, s.force});

  sim::Recording fl({"l_mtu", "l_norm", "f_norm"}), fv({"mtu_velocity", "v_norm", "f_norm"});
  if (spec.curves) {
    const muscle::MuscleParams& p = spec.muscle;
    const double l_rest = p.l_slack + p.l_opt;
    for (const auto& pt :
         muscle::force_length_sweep(p, l_rest - 0.6 * p.l_opt, l_rest + 0.8 * p.l_opt, 29, 1.0))
      fl.append({pt.l_mtu, pt.l_ce_norm, pt.force_norm});
    const double v_lim = p.v_max * p.l_opt;
    for (const auto& pt : muscle::force_velocity_sweep(p, -0.95 * v_lim, 0.6 * v_lim, 25, 1.0))
      fv.append({pt.mtu_velocity, pt.v_ce_norm, pt.force_norm});
  }
  std::filesystem::create_directories(out_dir);
  rec.write_csv(out_dir / "timeseries.csv");
  if (spec.curves) {
    fl.write_csv(out_dir / "curves_fl.csv");
    fv.write_csv(out_dir / "curves_fv.csv");
    render::plot_muscle_curves({{(out_dir / "curves_fl.csv").string(), spec.name}},
                               {{(out_dir / "curves_fv.csv").string(), spec.name}},
                               (out_dir / "curves.png").string());
  }
  const muscle::BenchSample& last = samples.back();
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "scenario" << YAML::Value;
  emit_string(y, spec.name);
  y << YAML::Key << "kind" << YAML::Value << "muscle";
  const auto line = [&](const char* key, double value) {
    y << YAML::Key << key << YAML::Value;
    emit_number(y, value);
  };
  line("duration", spec.duration);
  line("final_force", last.force);
  line("final_force_over_f_max", last.force / spec.muscle.f_max);
  line("final_activation", last.act);
  line("final_l_ce", last.l_ce);
  line("final_l_ce_over_l_opt", last.l_ce / spec.muscle.l_opt);
  line("final_v_ce", last.v_ce);
  y << YAML::EndMap;
  sim::write_file_atomically(out_dir / "summary.yaml", emitted_text(y));
  return last;
}

}  // namespace felis::scenarios
