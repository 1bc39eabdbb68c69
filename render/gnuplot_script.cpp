#include "render/gnuplot_script.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/common/atomic_file.hpp"
#include "render/subprocess.hpp"

namespace felis::render {

namespace fs = std::filesystem;

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') quoted += '\'';
    quoted += c;
  }
  return quoted + "'";
}

std::string csv_path_from(const std::string& csv_path, const std::string& png_path) {
  std::error_code error;
  const fs::path csv = fs::absolute(csv_path, error);
  if (error) return csv_path;
  const fs::path png_dir = fs::absolute(png_path, error).parent_path();
  if (error) return csv.string();
  const fs::path relative = csv.lexically_relative(png_dir);
  return relative.empty() ? csv.string() : relative.string();
}

std::string run_label(const PlotRun& run) {
  if (!run.label.empty()) return run.label;
  const fs::path directory = fs::absolute(run.csv_path).parent_path().filename();
  return directory.empty() ? run.csv_path : directory.string();
}

PlotFiles write_and_run_gnuplot(const std::string& png_path, const std::string& title,
                                const std::string& body, int width, int height,
                                const PlotStyle& style) {
  const fs::path png = fs::absolute(png_path);
  const fs::path directory = png.parent_path();
  fs::path script = png;
  script.replace_extension(".gp");
  std::error_code error;
  fs::create_directories(directory, error);

  std::string text;
  text += "# " + title + "\n";
  // No absolute path in the script: committed figures must not depend on where they were made.
  text += "# Written by felis (render/plots.cpp). Restyle freely, then rerun from this folder:\n";
  text += "#   gnuplot " + script.filename().string() + "\n";
  text += "if (!exists(\"out\")) out = " + gnuplot_quote(png.filename().string()) + "\n";
  text += "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
          " font " + gnuplot_quote(style.font) + " noenhanced butt linewidth " +
          std::to_string(style.line_width) + "\n";
  text += "set output out\n";
  text += "set datafile separator comma\n";
  text += "set datafile columnheaders\n";
  text += "set grid lc rgb '#d0d0d0'\n";
  text += "set key top right opaque box lc rgb '#c0c0c0'\n";
  text += body;
  text += "unset multiplot\nunset output\n";

  write_file_atomically(script, text);

  PendingFile pending_png(png);
  const ProcessResult result = run_process(
      {style.gnuplot, "-e", "out=" + gnuplot_quote(pending_png.temporary().filename().string()),
       script.filename().string()},
      directory.string());
  if (result.exit_status != 0 || !fs::exists(pending_png.temporary()) ||
      fs::file_size(pending_png.temporary(), error) == 0) {
    throw std::runtime_error("gnuplot failed on " + script.string() + " (exit " +
                             std::to_string(result.exit_status) + "): " + result.error_output);
  }
  pending_png.commit();
  return {png.string(), script.string()};
}

}  // namespace felis::render
