#include "render/plots.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/common/legs.hpp"
#include "engine/common/number_text.hpp"
#include "engine/sim/timeseries_columns.hpp"
#include "render/csv_header.hpp"
#include "render/gnuplot_script.hpp"

namespace felis::render {

namespace {

const std::array<std::string, 4> kLineColours = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};

// A column named in a `using` clause ("name" picks the column by its header).
std::string column_name(const std::string& name) { return "\"" + name + "\""; }

// `'file' using "x":"y" <style and title>`, one element of a plot command.
std::string series(const std::string& file, const std::string& x, const std::string& y,
                   const std::string& style_and_title) {
  return gnuplot_quote(file) + " using " + column_name(x) + ":" + column_name(y) + " " +
         style_and_title;
}

std::string join_plot(const std::vector<std::string>& elements) {
  std::string command = "plot ";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    command += (i ? ", \\\n     " : "") + elements[i];
  }
  return command + "\n";
}

void require_runs(const std::vector<PlotRun>& runs, const char* function) {
  if (runs.empty()) throw std::invalid_argument(std::string(function) + ": no runs to plot");
}

int figure_width(std::size_t columns, const PlotStyle& style) {
  return std::max(style.width, style.column_width * static_cast<int>(columns));
}

int figure_height(int rows, const PlotStyle& style) {
  return std::max(style.height, style.row_height * rows);
}

std::string multiplot(int rows, std::size_t columns, const std::string& title) {
  return "set multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) +
         " columnsfirst title " + gnuplot_quote(title) + " font ',14'\n";
}

// Time between the first two samples of column `t_column` (1-based); 0.005 s if unknown.
double sample_interval(const std::string& csv_path, int t_column) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);  // header
  double times[2] = {0.0, 0.0};
  for (double& time : times) {
    if (!std::getline(in, line)) return 0.005;
    std::stringstream fields(line);
    std::string field;
    for (int c = 1; c <= t_column && std::getline(fields, field, ','); ++c) {
    }
    try {
      time = std::stod(field);
    } catch (const std::exception&) {
      return 0.005;
    }
  }
  const double step = times[1] - times[0];
  return step > 0.0 ? step : 0.005;
}

}  // namespace

PlotFiles plot_torque(const std::vector<PlotRun>& runs, const std::string& png_path,
                      const PlotStyle& style) {
  require_runs(runs, "plot_torque");
  const std::string title = "Muscle torque per joint (cf. paper Fig. 8)";
  std::string body = multiplot(4, runs.size(), title);
  for (const PlotRun& run : runs) {
    const CsvHeader header(run.csv_path, run.columns);
    header.require("t");
    const std::string file = csv_path_from(run.csv_path, png_path);
    for (int leg_index = 0; leg_index < kLegCount; ++leg_index) {
      const std::string leg = kLegNames[leg_index];
      std::vector<std::string> elements;
      for (int j = 0; j < kJointsPerLeg; ++j) {
        const std::string joint = joint_name(leg_index, j);
        const std::string column = sim::columns::joint_column(leg_index, j, "torque");
        header.require(column);
        elements.push_back(
            series(file, "t", column,
                   "with lines lc rgb '" + kLineColours[j] + "' title " + gnuplot_quote(joint)));
      }
      body += "set title " + gnuplot_quote(run_label(run) + ": " + leg) + "\n";
      body += "set ylabel " + gnuplot_quote(leg + " torque (N m)") + "\n";
      body += leg_index + 1 == kLegCount ? "set xlabel 'time (s)'\n" : "unset xlabel\n";
      body += join_plot(elements);
    }
  }
  return write_and_run_gnuplot(png_path, title, body, figure_width(runs.size(), style),
                               figure_height(4, style), style);
}

PlotFiles plot_torso(const std::vector<PlotRun>& runs, const std::string& png_path,
                     const PlotStyle& style) {
  require_runs(runs, "plot_torso");
  const std::string title = "Torso acceleration and speed (cf. paper Fig. 7)";
  std::string body = multiplot(2, runs.size(), title);
  for (const PlotRun& run : runs) {
    const CsvHeader header(run.csv_path, run.columns);
    header.require("t");
    header.require("torso_ax");
    header.require("torso_vx");
    const std::string file = csv_path_from(run.csv_path, png_path);
    std::vector<std::string> acceleration = {
        series(file, "t", "torso_ax", "with lines lc rgb '#1f77b4' title 'forward a_x'")};
    if (header.has("torso_az")) {
      acceleration.push_back(
          series(file, "t", "torso_az", "with lines lc rgb '#d62728' title 'vertical a_z'"));
    }
    body += "set title " + gnuplot_quote(run_label(run) + ": torso acceleration") + "\n";
    body += "set ylabel 'acceleration (m/s²)'\nunset xlabel\n";
    body += join_plot(acceleration);
    body += "set title " + gnuplot_quote(run_label(run) + ": forward speed") + "\n";
    body += "set ylabel 'speed v_x (m/s)'\nset xlabel 'time (s)'\n";
    body += join_plot({series(file, "t", "torso_vx", "with lines lc rgb '#2ca02c' title 'v_x'")});
  }
  return write_and_run_gnuplot(png_path, title, body, figure_width(runs.size(), style),
                               figure_height(2, style), style);
}

PlotFiles plot_pf(const std::vector<PlotRun>& runs, const std::string& png_path,
                  const PlotStyle& style) {
  require_runs(runs, "plot_pf");
  const std::string title = "Pattern-formation signals per leg (cf. paper Fig. 5)";
  std::string body = multiplot(2, runs.size(), title);
  for (const PlotRun& run : runs) {
    const CsvHeader header(run.csv_path, run.columns);
    header.require("t");
    const std::string file = csv_path_from(run.csv_path, png_path);
    for (int limb = 0; limb < 2; ++limb) {
      std::vector<std::string> elements;
      for (int side = 0; side < 2; ++side) {
        const int leg_index = 2 * limb + side;
        const std::string leg = kLegNames[leg_index];
        const std::string& colour_pf1 = kLineColours[2 * side];
        const std::string& colour_pf2 = kLineColours[2 * side + 1];
        for (const auto& [signal, colour] : {std::pair{std::string("pf1"), colour_pf1},
                                             std::pair{std::string("pf2"), colour_pf2}}) {
          const std::string column = sim::columns::leg_column(leg_index, signal);
          header.require(column);
          elements.push_back(series(
              file, "t", column,
              "with lines lc rgb '" + colour + "' title " + gnuplot_quote(leg + " " + signal)));
        }
        const std::string rg = sim::columns::leg_column(leg_index, "rg");
        if (header.has(rg)) {
          elements.push_back(series(file, "t", rg,
                                    "with lines dt 2 lw 1 lc rgb '" + colour_pf1 + "' title " +
                                        gnuplot_quote(leg + " RG")));
        }
      }
      body += "set title " +
              gnuplot_quote(run_label(run) +
                            (limb == 0 ? ": forelimb (LF, RF)" : ": hindlimb (LH, RH)")) +
              "\n";
      body += "set ylabel 'PF output'\nset key outside right top\n";
      body += limb == 1 ? "set xlabel 'time (s)'\n" : "unset xlabel\n";
      body += join_plot(elements);
    }
  }
  return write_and_run_gnuplot(png_path, title, body, figure_width(runs.size(), style),
                               figure_height(2, style), style);
}

PlotFiles plot_gait(const std::vector<PlotRun>& runs, const std::string& png_path,
                    const PlotStyle& style) {
  require_runs(runs, "plot_gait");
  const std::string title = "Footfall diagram (bars: stance)";
  std::string body = multiplot(1, runs.size(), title);
  body += "set ytics (";
  for (int i = 0; i < kLegCount; ++i) {
    body += (i ? ", " : "") + gnuplot_quote(kLegNames[i]) + " " + std::to_string(4 - i);
  }
  body += ")\nset yrange [0.4:4.6]\nset xlabel 'time (s)'\nunset ylabel\nunset key\n";
  body += "set grid noytics xtics\nset autoscale xfix\n";
  for (const PlotRun& run : runs) {
    const CsvHeader header(run.csv_path, run.columns);
    header.require("t");
    const std::string file = csv_path_from(run.csv_path, png_path);
    const double step = sample_interval(run.csv_path, header.require("t"));
    std::vector<std::string> elements;
    for (int i = 0; i < kLegCount; ++i) {
      const std::string column = sim::columns::leg_column(i, "stance");
      header.require(column);
      // One box per stance sample, sample_interval wide, so each stance phase is one bar.
      elements.push_back(gnuplot_quote(file) + " using (column(\"t\")):(column(\"" + column +
                         "\") > 0.5 ? " + std::to_string(4 - i) + " : NaN):(" + "0.52 * " +
                         number_text(step) + "):(0.3) with boxxyerror fs solid 1.0 " +
                         "noborder lc rgb '" + (is_forelimb(i) ? "#1f77b4" : "#2ca02c") +
                         "' notitle");
    }
    body += "set title " + gnuplot_quote(run_label(run)) + "\n";
    body += join_plot(elements);
  }
  return write_and_run_gnuplot(png_path, title, body, figure_width(runs.size(), style),
                               std::max(style.height / 2, style.row_height), style);
}

PlotFiles plot_muscle_curves(const std::vector<PlotRun>& force_length,
                             const std::vector<PlotRun>& force_velocity,
                             const std::string& png_path, const PlotStyle& style) {
  if (force_length.empty() && force_velocity.empty()) {
    throw std::invalid_argument("plot_muscle_curves: no curves to plot");
  }
  const std::string title = "Hill-type muscle: force-length and force-velocity";
  std::string body = "set multiplot layout 1,2 title " + gnuplot_quote(title) + " font ',14'\n";
  std::vector<std::string> length_elements;
  for (std::size_t i = 0; i < force_length.size(); ++i) {
    const PlotRun& run = force_length[i];
    const CsvHeader header(run.csv_path, run.columns);
    header.require("l_norm");
    header.require("f_norm");
    const std::string file = csv_path_from(run.csv_path, png_path);
    const std::string& colour = kLineColours[i % kLineColours.size()];
    length_elements.push_back(series(
        file, "l_norm", "f_norm",
        "with lines lc rgb '" + colour + "' title " + gnuplot_quote(run_label(run) + " active")));
    if (header.has("f_passive")) {
      length_elements.push_back(series(file, "l_norm", "f_passive",
                                       "with lines dt 2 lc rgb '" + colour + "' title " +
                                           gnuplot_quote(run_label(run) + " passive")));
    }
  }
  body += "set title 'force-length'\nset xlabel 'fibre length l_CE / l_opt'\n";
  body += "set ylabel 'force / F_max'\n";
  body += length_elements.empty()
              ? "set label 1 'no data' at graph 0.5,0.5 center\nplot NaN notitle\nunset label 1\n"
              : join_plot(length_elements);
  std::vector<std::string> velocity_elements;
  for (std::size_t i = 0; i < force_velocity.size(); ++i) {
    const PlotRun& run = force_velocity[i];
    const CsvHeader header(run.csv_path, run.columns);
    header.require("v_norm");
    header.require("f_norm");
    velocity_elements.push_back(series(csv_path_from(run.csv_path, png_path), "v_norm", "f_norm",
                                       "with lines lc rgb '" +
                                           kLineColours[i % kLineColours.size()] + "' title " +
                                           gnuplot_quote(run_label(run))));
  }
  body += "set title 'force-velocity'\n";
  body += "set xlabel 'fibre velocity v_CE / v_max (shortening < 0)'\n";
  body += "set ylabel 'force / F_max'\n";
  body += velocity_elements.empty()
              ? "set label 1 'no data' at graph 0.5,0.5 center\nplot NaN notitle\n"
              : join_plot(velocity_elements);
  return write_and_run_gnuplot(png_path, title, body, style.width, style.height / 2 + 100, style);
}

PlotFiles plot_pareto(const std::vector<PlotRun>& generations, const std::string& png_path,
                      const PlotStyle& style) {
  require_runs(generations, "plot_pareto");
  const std::string title = "Pareto fronts by generation (cf. paper Fig. 4)";
  std::string body = "set title " + gnuplot_quote(title) + "\n";
  body +=
      "set xlabel 'F1: stimulation + fall + distance penalty (Eq. 28)'\nset ylabel 'F2: torso "
      "oscillation (Eq. 29)'\n";
  body += "set key top right\n";
  std::vector<std::string> elements;
  const int count = static_cast<int>(generations.size());
  for (int i = 0; i < count; ++i) {
    const PlotRun& run = generations[i];
    const CsvHeader header(run.csv_path, run.columns);
    header.require("F1");
    header.require("F2");
    // Later generations darker: a blue ramp from light to dark.
    const double shade = count > 1 ? static_cast<double>(i) / (count - 1) : 1.0;
    char colour[16];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(160 - 140 * shade),
                  static_cast<int>(190 - 150 * shade), static_cast<int>(240 - 90 * shade));
    elements.push_back(series(csv_path_from(run.csv_path, png_path), "F1", "F2",
                              "with points pt 7 ps 1.2 lc rgb '" + std::string(colour) +
                                  "' title " + gnuplot_quote(run_label(run))));
  }
  body += join_plot(elements);
  return write_and_run_gnuplot(png_path, title, body, style.width, style.height, style);
}

}  // namespace felis::render
