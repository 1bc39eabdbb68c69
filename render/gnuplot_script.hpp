// Writing a gnuplot script beside its PNG and running it (helpers for plots.cpp).
#pragma once

#include <string>

#include "render/plots.hpp"

namespace felis::render {

// A gnuplot single-quoted string literal ('' stands for a quote inside).
std::string gnuplot_quote(const std::string& text);

// `csv_path` as the script should name it: relative to the PNG's directory when possible.
std::string csv_path_from(const std::string& csv_path, const std::string& png_path);

// The run's label, or its CSV's directory name when the label is empty.
std::string run_label(const PlotRun& run);

// Writes <png stem>.gp = preamble (terminal pngcairo width x height, CSV settings) + body, runs
// gnuplot in the PNG's directory, renames its output into place and checks it is non-empty.
// Throws std::runtime_error with gnuplot's messages on failure.
PlotFiles write_and_run_gnuplot(const std::string& png_path, const std::string& title,
                                const std::string& body, int width, int height,
                                const PlotStyle& style);

}  // namespace felis::render
