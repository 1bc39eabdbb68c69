#include "scenarios/pareto_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "engine/sim/recording.hpp"
#include "render/plots.hpp"

namespace felis::scenarios {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(trim(field));
  return fields;
}

std::vector<GenerationFile> generation_files(const fs::path& generations_dir) {
  std::vector<GenerationFile> files;
  std::error_code error;
  if (!fs::is_directory(generations_dir, error)) return files;
  static const std::regex name("gen_([0-9]+)\\.csv");
  for (const fs::directory_entry& entry : fs::directory_iterator(generations_dir, error)) {
    std::smatch match;
    const std::string filename = entry.path().filename().string();
    if (entry.is_regular_file() && std::regex_match(filename, match, name))
      files.push_back({std::stoi(match[1].str()), entry.path()});
  }
  std::sort(files.begin(), files.end(), [](const GenerationFile& a, const GenerationFile& b) {
    return a.generation < b.generation;
  });
  return files;
}

}  // namespace

std::optional<OptimizationRecord> find_optimization_record(const fs::path& dir, std::string* why) {
  std::error_code error;
  OptimizationRecord best;
  if (fs::is_directory(dir / "generations", error)) {
    best = {dir, generation_files(dir / "generations")};
  } else if (fs::is_directory(dir, error)) {
    std::vector<fs::path> runs;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
      if (entry.is_directory()) runs.push_back(entry.path());
    std::sort(runs.begin(), runs.end());
    for (const fs::path& run : runs) {
      std::vector<GenerationFile> files = generation_files(run / "generations");
      if (files.size() > best.generations.size()) best = {run, std::move(files)};
    }
  }
  if (best.generations.empty()) {
    if (why)
      *why = "no optimisation record: no generations/gen_NNNN.csv in " + dir.string() +
             " or its subfolders (run `felis optimize` and commit its output there)";
    return std::nullopt;
  }
  return best;
}

std::vector<Objectives> read_objectives(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw std::runtime_error("cannot read " + csv.string());
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const char* name) {
    const auto found = std::find(header.begin(), header.end(), name);
    if (found == header.end())
      throw std::runtime_error("no column '" + std::string(name) + "' in " + csv.string());
    return static_cast<std::size_t>(found - header.begin());
  };
  const std::size_t f1 = column("F1"), f2 = column("F2");
  std::vector<Objectives> points;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = split_csv_line(line);
    try {
      if (fields.size() <= std::max(f1, f2)) throw std::invalid_argument("short row");
      points.push_back({std::stod(fields[f1]), std::stod(fields[f2])});
    } catch (const std::exception&) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_number) +
                               ": expected numbers in columns F1 and F2");
    }
  }
  return points;
}

std::vector<Objectives> pareto_front(std::vector<Objectives> points) {
  // Sweep in order of F1 (ties: smaller F2 first); a point is on the front when its F2 is below
  // every F2 seen so far.
  std::sort(points.begin(), points.end(), [](const Objectives& a, const Objectives& b) {
    return a.F1 < b.F1 || (a.F1 == b.F1 && a.F2 < b.F2);
  });
  std::vector<Objectives> front;
  double best_f2 = INFINITY;
  for (const Objectives& point : points) {
    if (point.F2 < best_f2) {
      front.push_back(point);
      best_f2 = point.F2;
    }
  }
  return front;
}

std::vector<std::size_t> evenly_spaced_indices(std::size_t available, int count) {
  std::vector<std::size_t> indices;
  if (available == 0 || count <= 0) return indices;
  if (count == 1 || available == 1) return {available - 1};
  const std::size_t n = std::min<std::size_t>(available, static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t index = static_cast<std::size_t>(
        std::lround(static_cast<double>(i) * static_cast<double>(available - 1) / (n - 1)));
    if (indices.empty() || index != indices.back()) indices.push_back(index);
  }
  return indices;
}

ParetoFigure write_pareto_figure(const OptimizationRecord& record, int count,
                                 const fs::path& data_dir, const fs::path& png) {
  ParetoFigure figure;
  std::vector<render::PlotRun> runs;
  fs::create_directories(data_dir);
  for (std::size_t index : evenly_spaced_indices(record.generations.size(), count)) {
    const GenerationFile& file = record.generations[index];
    std::vector<Objectives> front = pareto_front(read_objectives(file.csv));
    char name[48];
    std::snprintf(name, sizeof name, "pareto_gen_%04d.csv", file.generation);
    std::string text = "F1,F2\n";
    char row[64];
    for (const Objectives& point : front) {
      std::snprintf(row, sizeof row, "%.9g,%.9g\n", point.F1, point.F2);
      text += row;
    }
    sim::write_file_atomically(data_dir / name, text);
    runs.push_back({(data_dir / name).string(), "generation " + std::to_string(file.generation)});
    figure.generations.push_back(file.generation);
    figure.fronts.push_back(std::move(front));
  }
  render::plot_pareto(runs, png.string());
  return figure;
}

}  // namespace felis::scenarios
