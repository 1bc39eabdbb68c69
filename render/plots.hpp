// Figures through gnuplot (pngcairo): each writes <name>.gp beside <name>.png so a user can
// restyle the script and rerun it (`cd <dir> && gnuplot <name>.gp`), runs gnuplot and checks the
// PNG. Columns are looked up by header name; a missing one throws std::runtime_error naming the
// column and the file. Several runs become side-by-side columns of panels (e.g. three gaits).
#pragma once

#include <string>
#include <vector>

namespace felis::render {

// One CSV to plot. label titles its column of panels / its legend entry; empty: the name of the
// CSV's directory (e.g. results/runs/walk/timeseries.csv -> "walk").
struct PlotRun {
  std::string csv_path;
  std::string label;
  // The CSV's header when the caller has it in memory (sim::Recording::columns()); empty: the
  // plot reads it from the file.
  std::vector<std::string> columns = {};
};

struct PlotStyle {
  int width = 1200;                 // px, figure width for one run; default 1200
  int height = 800;                 // px, figure height; default 800 (taller for many rows)
  int column_width = 600;           // px per run when several runs sit side by side; default 600
  int row_height = 220;             // px, minimum per row of panels; default 220
  std::string font = "Sans,12";     // pngcairo font; default "Sans,12"
  double line_width = 1.5;          // default 1.5
  std::string gnuplot = "gnuplot";  // executable, looked up on PATH; default "gnuplot"
};

struct PlotFiles {
  std::string png;     // the figure
  std::string script;  // the gnuplot script that made it (same directory, .gp)
};

// Fig. 8: muscle torque per joint, one panel per leg (LF RF LH RH); columns
// `<leg>_<joint>_torque` (N m; joints shoulder elbow wrist / hip knee ankle) against `t` (s).
PlotFiles plot_torque(const std::vector<PlotRun>& runs, const std::string& png_path,
                      const PlotStyle& style = {});

// Fig. 7: torso acceleration `torso_ax` (and `torso_az` if present, m/s^2) and forward speed
// `torso_vx` (m/s) against `t`.
PlotFiles plot_torso(const std::vector<PlotRun>& runs, const std::string& png_path,
                     const PlotStyle& style = {});

// Fig. 5: pattern-formation outputs `<leg>_pf1`, `<leg>_pf2` (and the rhythm generator
// `<leg>_rg`, dashed, if present); a forelimb panel (LF, RF) and a hindlimb panel (LH, RH).
PlotFiles plot_pf(const std::vector<PlotRun>& runs, const std::string& png_path,
                  const PlotStyle& style = {});

// Footfall diagram: a bar per leg wherever `<leg>_stance` > 0.5, against `t`.
PlotFiles plot_gait(const std::vector<PlotRun>& runs, const std::string& png_path,
                    const PlotStyle& style = {});

// Muscle curves, two panels. force_length CSVs: `l_norm` (l_CE / l_opt), `f_norm` (active
// force-length factor) and optionally `f_passive` (parallel-elastic force / F_max, dashed).
// force_velocity CSVs: `v_norm` (v_CE / v_max, shortening negative), `f_norm`. One line per run.
PlotFiles plot_muscle_curves(const std::vector<PlotRun>& force_length,
                             const std::vector<PlotRun>& force_velocity,
                             const std::string& png_path, const PlotStyle& style = {});

// Fig. 4: Pareto fronts, one CSV per generation with columns `F1`, `F2` (label = legend, e.g.
// "generation 50"), all on one chart.
PlotFiles plot_pareto(const std::vector<PlotRun>& generations, const std::string& png_path,
                      const PlotStyle& style = {});

}  // namespace felis::render
