#include "scenarios/pareto_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "engine/common/csv.hpp"
#include "engine/common/number_text.hpp"
#include "engine/optimize/pareto_front.hpp"
#include "engine/sim/recording.hpp"
#include "render/plots.hpp"

namespace felis::scenarios {

namespace fs = std::filesystem;

namespace {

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
  const CsvTable table = CsvTable::read(csv);
  const std::size_t f1 = table.column("F1"), f2 = table.column("F2");
  std::vector<Objectives> points;
  for (std::size_t row = 0; row < table.rows(); ++row)
    points.push_back({table.number(row, f1), table.number(row, f2)});
  return points;
}

std::vector<Objectives> pareto_front(std::vector<Objectives> points) {
  // The optimiser's non-dominated sort (engine/optimize/pareto_front.hpp), so the figure shows
  // the front the optimiser ranked: equal points are all on it (neither dominates the other).
  std::vector<optimize::ObjectiveVector> f;
  for (const Objectives& point : points) f.push_back({point.F1, point.F2});
  std::vector<Objectives> front;
  for (std::size_t i : optimize::pareto_indices(f)) front.push_back(points[i]);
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
  // The fronts of an earlier record (other generation numbers) would otherwise stay beside the
  // new ones: remove every pareto_gen_*.csv first.
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(data_dir, error)) {
    const std::string file_name = entry.path().filename().string();
    if (file_name.rfind("pareto_gen_", 0) == 0 && entry.path().extension() == ".csv")
      fs::remove(entry.path(), error);
  }
  for (std::size_t index : evenly_spaced_indices(record.generations.size(), count)) {
    const GenerationFile& file = record.generations[index];
    std::vector<Objectives> front = pareto_front(read_objectives(file.csv));
    char name[48];
    std::snprintf(name, sizeof name, "pareto_gen_%04d.csv", file.generation);
    std::string text;
    append_csv_row(text, {"F1", "F2"});
    for (const Objectives& point : front) {
      const double row[2] = {point.F1, point.F2};
      append_csv_row(text, row, 2);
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
