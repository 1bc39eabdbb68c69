#include "scenarios/figures_command.hpp"

#include <cstdio>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>

#include "engine/common/atomic_file.hpp"
#include "engine/common/legs.hpp"
#include "engine/common/number_text.hpp"
#include "engine/sim/recording.hpp"
#include "engine/sim/timeseries_columns.hpp"
#include "render/gnuplot_script.hpp"
#include "render/plots.hpp"
#include "render/png_reader.hpp"
#include "scenarios/pareto_record.hpp"
#include "scenarios/run_outputs.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario_loader.hpp"
#include "scenarios/yaml_text.hpp"

namespace felis::scenarios {

namespace fs = std::filesystem;

namespace {

// A missing input: the figure is skipped with --skip-missing, else it fails.
struct MissingInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct GaitRun {
  std::string name;
  fs::path scenario;
  sim::Summary summary;
  fs::path data_csv;                 // out/data/<name>.csv: the columns the figures use
  fs::path snapshots;                // out/data/<name>_snapshots.png
  std::vector<std::string> columns;  // data_csv's header, from the recording in memory
};

// The recorded columns the figures draw: torso (Fig. 7), joint torques (Fig. 8), stance, PF and
// RG signals (Fig. 5). Absent ones are simply not written.
bool figure_column(const std::string& name) {
  static const std::set<std::string> wanted = [] {
    std::set<std::string> names{sim::columns::kTime};
    for (const auto& group : {sim::columns::torso_columns(), sim::columns::per_joint("torque"),
                              sim::columns::per_leg({"stance", "grf", "pf1", "pf2", "rg"})})
      names.insert(group.begin(), group.end());
    return names;
  }();
  return wanted.count(name) > 0;
}

// Writes the figure columns of `recording` to `csv`; returns their names (the file's header).
std::vector<std::string> write_figure_data(const sim::Recording& recording, const fs::path& csv) {
  std::vector<int> picked;
  std::vector<std::string> names;
  for (std::size_t c = 0; c < recording.columns().size(); ++c) {
    if (!figure_column(recording.columns()[c])) continue;
    picked.push_back(static_cast<int>(c));
    names.push_back(recording.columns()[c]);
  }
  recording.write_csv(csv, picked);
  return names;
}

std::optional<GaitRun> run_gait(const fs::path& scenario, const FiguresOptions& options,
                                const fs::path& data_dir) {
  if (!fs::exists(scenario)) throw MissingInput("no scenario file " + scenario.string());
  ScenarioSpec spec = load_scenario(scenario, options.overrides);
  spec.output.timeseries = true;
  spec.output.summary = true;
  spec.output.snapshots = true;
  spec.output.video = options.video;
  spec.output.plots = false;  // the figures below draw all gaits together
  RunOptions run;
  run.out_dir = options.out_dir / "runs" / spec.name;
  run.render = true;
  run.progress = options.progress;
  if (options.progress)
    std::cerr << "felis figures: running " << spec.name << " (" << scenario.string() << ", "
              << spec.episode.duration << " s)\n";
  const sim::EpisodeResult result = run_scenario(spec, run);
  GaitRun gait{spec.name,
               scenario,
               result.summary,
               data_dir / (spec.name + ".csv"),
               data_dir / (spec.name + "_snapshots.png"),
               {}};
  gait.columns = write_figure_data(result.recording, gait.data_csv);
  copy_file_atomically(run.out_dir / "snapshots.png", gait.snapshots);
  return gait;
}

std::vector<render::PlotRun> plot_runs(const std::vector<GaitRun>& gaits,
                                       const std::vector<std::string>& needed) {
  if (gaits.empty()) throw MissingInput("no gait run succeeded");
  std::vector<render::PlotRun> runs;
  for (const GaitRun& gait : gaits) {
    const std::string missing = first_missing_column(gait.columns, needed);
    if (!missing.empty())
      throw MissingInput("no column '" + missing + "' in the " + gait.name +
                         " recording (the controller does not record it)");
    runs.push_back({gait.data_csv.string(), gait.name, gait.columns});
  }
  return runs;
}

// Fig. 6: each gait's snapshot strip, one row per gait with its name above it.
void plot_snapshot_rows(const std::vector<GaitRun>& gaits, const fs::path& png) {
  if (gaits.empty()) throw MissingInput("no gait run succeeded");
  const render::Image first = render::read_png(gaits.front().snapshots.string());
  const int title_height = 40, row_height = first.height + title_height, figure_title = 60;
  const std::string title = "Snapshots of each gait (cf. paper Fig. 6)";
  std::string body = "set multiplot layout " + std::to_string(gaits.size()) + ",1 title " +
                     render::gnuplot_quote(title) + " font ',14'\n";
  body += "unset grid\nunset border\nunset tics\nunset key\nset size ratio -1\n";
  body += "set lmargin 0\nset rmargin 0\nset bmargin 0\nset tmargin 2\n";
  body += "set xrange [-0.5:" + std::to_string(first.width) + "-0.5]\n";
  body += "set yrange [-0.5:" + std::to_string(first.height) + "-0.5]\n";
  for (const GaitRun& gait : gaits) {
    body += "set title " + render::gnuplot_quote(gait.name) + "\n";
    body += "plot " +
            render::gnuplot_quote(render::csv_path_from(gait.snapshots.string(), png.string())) +
            " binary filetype=png with rgbimage\n";
  }
  render::write_and_run_gnuplot(png.string(), title, body, first.width,
                                static_cast<int>(gaits.size()) * row_height + figure_title,
                                render::PlotStyle{});
}

struct ParetoSummary {
  fs::path record;
  ParetoFigure figure;
};

ParetoSummary plot_pareto_record(const FiguresOptions& options, const fs::path& data_dir,
                                 const fs::path& png) {
  std::string why;
  const std::optional<OptimizationRecord> record =
      find_optimization_record(options.optimization, &why);
  if (!record) throw MissingInput(why);
  return {record->run_dir, write_pareto_figure(*record, options.pareto_generations, data_dir, png)};
}

std::string metrics_text(const std::vector<GaitRun>& gaits,
                         const std::optional<ParetoSummary>& pareto,
                         const std::vector<std::pair<std::string, std::string>>& figure_status,
                         const MetricTolerance& tolerance) {
  YAML::Emitter y;
  const auto number = [&](const std::string& key, double value) {
    y << YAML::Key << key << YAML::Value;
    emit_number(y, value);
  };
  const auto text = [&](const std::string& key, const std::string& value) {
    y << YAML::Key << key << YAML::Value;
    emit_string(y, value);
  };
  y << YAML::Comment(
           "felis figures: the numbers behind fig4-fig8 (regenerate: build/felis figures).")
    << YAML::Newline
    << YAML::Comment(
           "`felis figures --check <this file>` fails when a number drifts beyond "
           "check_tolerance:")
    << YAML::Newline
    << YAML::Comment(
           "|fresh - committed| <= absolute + relative * |committed|; other values "
           "must match.")
    << YAML::Newline;
  y << YAML::BeginMap;
  y << YAML::Key << "check_tolerance" << YAML::Value << YAML::BeginMap;
  number("relative", tolerance.relative);
  number("absolute", tolerance.absolute);
  y << YAML::EndMap;
  y << YAML::Key << "figures" << YAML::Value << YAML::BeginMap;
  for (const auto& [figure, status] : figure_status) text(figure, status);
  y << YAML::EndMap;
  y << YAML::Key << "gaits" << YAML::Value << YAML::BeginMap;
  for (const GaitRun& gait : gaits) {
    const sim::Summary& s = gait.summary;
    y << YAML::Key;
    emit_string(y, gait.name);
    y << YAML::Value << YAML::BeginMap;
    text("scenario", gait.scenario.generic_string());
    number("duration", s.duration);
    number("distance", s.distance);
    number("mean_speed", s.mean_speed);
    number("steady_speed", s.steady_speed);
    y << YAML::Key << "fell" << YAML::Value << s.fell;
    number("t_stop", s.t_stop);
    if (s.fell) text("fall_reason", s.fall_reason);
    y << YAML::Key << "torso_ax_range" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << yaml_number_text(s.torso_ax_min) << yaml_number_text(s.torso_ax_max) << YAML::EndSeq;
    number("torso_ax_rms", s.torso_ax_rms);
    number("torso_height_mean", s.torso_height_mean);
    number("F1", s.fitness.F1);
    number("F2", s.fitness.F2);
    number("f_stim", s.fitness.f_stim);
    number("f_fall", s.fitness.f_fall);
    number("f_dis", s.fitness.f_dis);
    number("f_osc", s.fitness.f_osc);
    number("stride_frequency", s.gait.stride_frequency);
    y << YAML::Key << "strides" << YAML::Value << s.gait.strides;
    y << YAML::Key << "duty_factor" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (int leg = 0; leg < kLegCount; ++leg) number(kLegNames[leg], s.gait.duty_factor[leg]);
    y << YAML::EndMap;
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  if (pareto) {
    y << YAML::Key << "optimization" << YAML::Value << YAML::BeginMap;
    text("record", pareto->record.generic_string());
    y << YAML::Key << "generations" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < pareto->figure.generations.size(); ++i) {
      const std::vector<Objectives>& front = pareto->figure.fronts[i];
      const double f1_min = front.empty() ? 0.0 : front.front().F1;  // front is sorted by F1
      const double f2_min = front.empty() ? 0.0 : front.back().F2;   // ... so F2 falls along it
      y << YAML::Key << pareto->figure.generations[i] << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "front_size" << YAML::Value << front.size();
      number("F1_min", f1_min);
      number("F2_min", f2_min);
      y << YAML::EndMap;
    }
    y << YAML::EndMap << YAML::EndMap;
  }
  y << YAML::EndMap;
  return emitted_text(y);
}

}  // namespace

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = {"fig4_pareto.png", "fig5_pf_input.png",
                                                 "fig6_snapshots.png", "fig7_torso.png",
                                                 "fig8_torque.png"};
  return names;
}

FiguresReport make_figures(const FiguresOptions& options) {
  FiguresReport report;
  const fs::path data_dir = options.out_dir / "data";
  fs::create_directories(data_dir);
  std::vector<std::pair<std::string, std::string>> status;

  // A missing input is skipped (--skip-missing) or fails; any other error fails.
  const auto attempt = [&](const std::string& what, const auto& make) {
    try {
      make();
      return true;
    } catch (const MissingInput& e) {
      (options.skip_missing ? report.skipped : report.failed).push_back(what + ": " + e.what());
    } catch (const std::exception& e) {
      report.failed.push_back(what + ": " + e.what());
    }
    return false;
  };

  std::vector<GaitRun> gaits;
  for (const fs::path& scenario : options.scenarios)
    attempt(scenario.string(), [&] {
      if (std::optional<GaitRun> gait = run_gait(scenario, options, data_dir))
        gaits.push_back(std::move(*gait));
    });

  std::optional<ParetoSummary> pareto;
  const auto figure = [&](const std::string& name, const auto& make) {
    const fs::path png = options.out_dir / name;
    if (options.progress) std::cerr << "felis figures: " << name << "\n";
    const bool made = attempt(name, [&] { make(png); });
    if (made) report.written.push_back(png);
    status.emplace_back(name, made ? "made" : "not made");
  };
  figure("fig4_pareto.png",
         [&](const fs::path& png) { pareto = plot_pareto_record(options, data_dir, png); });
  figure("fig5_pf_input.png", [&](const fs::path& png) {
    render::plot_pf(plot_runs(gaits, sim::columns::per_leg({"pf1", "pf2"})), png.string());
  });
  figure("fig6_snapshots.png", [&](const fs::path& png) { plot_snapshot_rows(gaits, png); });
  figure("fig7_torso.png", [&](const fs::path& png) {
    render::plot_torso(plot_runs(gaits, {"t", "torso_ax", "torso_vx"}), png.string());
  });
  figure("fig8_torque.png", [&](const fs::path& png) {
    render::plot_torque(plot_runs(gaits, sim::columns::per_joint("torque")), png.string());
  });

  const fs::path metrics = options.out_dir / "metrics.yaml";
  sim::write_file_atomically(metrics, metrics_text(gaits, pareto, status, options.tolerance));
  report.written.push_back(metrics);

  if (!options.check.empty()) {
    if (!fs::exists(options.check)) {
      report.failed.push_back("metrics check: no committed metrics file " + options.check.string());
    } else {
      const auto committed = flatten_yaml_file(options.check);
      report.drift = compare_metrics(committed, flatten_yaml_file(metrics),
                                     stored_tolerance(committed, options.tolerance));
    }
  }
  return report;
}

int run_figures_command(const FiguresOptions& options) {
  const FiguresReport report = make_figures(options);
  for (const fs::path& file : report.written)
    std::cerr << "felis figures: wrote " << file.string() << "\n";
  for (const std::string& line : report.skipped)
    std::cerr << "felis figures: skipped " << line << "\n";
  for (const std::string& line : report.failed)
    std::cerr << "felis figures: FAILED " << line << "\n";
  for (const std::string& line : report.drift)
    std::cerr << "felis figures: metrics drift: " << line << "\n";
  if (!options.check.empty() && report.drift.empty() && report.failed.empty())
    std::cerr << "felis figures: metrics match " << options.check.string() << "\n";
  return report.ok() ? 0 : 1;
}

}  // namespace felis::scenarios
