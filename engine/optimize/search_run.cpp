#include "engine/optimize/search_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "engine/optimize/output_files.hpp"

namespace felis::optimize {
namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Removes the temporary files of atomic writes that a kill (kill -9, an MPI job torn down) cut
// short: they are never read, but must not be mistaken for outputs.
void remove_torn_temporaries(const std::filesystem::path& out_dir, const RunFiles& files) {
  for (const std::filesystem::path& folder : {out_dir, files.generations}) {
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.is_regular_file() && is_temporary_sibling(entry.path()))
        std::filesystem::remove(entry.path());
    }
  }
}

void remove_previous_run(const RunFiles& files) {
  for (const auto& file :
       {files.checkpoint, files.journal, files.pareto, files.log, files.progress})
    std::filesystem::remove(file);
  if (std::filesystem::is_directory(files.generations)) {
    for (const auto& entry : std::filesystem::directory_iterator(files.generations)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("gen_", 0) == 0) std::filesystem::remove(entry.path());
    }
  }
}

}  // namespace

std::vector<std::vector<double>> OptimizationResult::objective_vectors() const {
  std::vector<std::vector<double>> f;
  for (const Evaluation& v : values)
    f.emplace_back(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(objectives));
  return f;
}

RunFiles::RunFiles(const std::filesystem::path& out)
    : checkpoint(out / "checkpoint.bin"),
      journal(out / "evaluations.journal"),
      generations(out / "generations"),
      pareto(out / "pareto.csv"),
      log(out / "optimize.log"),
      progress(out / "progress.csv") {}

std::vector<std::string> parameter_names(const std::vector<FreeParameter>& parameters) {
  std::vector<std::string> names;
  for (const FreeParameter& p : parameters) names.push_back(p.name);
  return names;
}

std::vector<std::string> value_names(const Objective& objective) {
  std::vector<std::string> names = objective.objective_names();
  for (const std::string& name : objective.measure_names()) names.push_back(name);
  return names;
}

std::string objective_signature(const Objective& objective) {
  std::string text;
  for (const std::string& name : objective.objective_names()) text += "objective " + name + "\n";
  for (const std::string& name : objective.measure_names()) text += "measure " + name + "\n";
  return text;
}

void prepare_run_folder(const std::filesystem::path& out_dir, const RunFiles& files, bool resume) {
  std::filesystem::create_directories(files.generations);
  remove_torn_temporaries(out_dir, files);
  if (!resume) remove_previous_run(files);
}

namespace {

// Whether the run resumes, decided before prepare_run_folder may remove an old checkpoint.
bool start_run_folder(const RunOptions& options, const RunFiles& files) {
  const bool resuming = options.resume && std::filesystem::exists(files.checkpoint);
  prepare_run_folder(options.out_dir, files, options.resume);
  return resuming;
}

}  // namespace

SearchRunSetup::SearchRunSetup(const RunOptions& options, unsigned threads,
                               const std::vector<FreeParameter>& parameters,
                               const Objective& objective)
    : files(options.out_dir),
      resuming(start_run_folder(options, files)),
      names(parameter_names(parameters)),
      value_names(optimize::value_names(objective)),
      thread_evaluator(threads),
      evaluator(options.evaluator ? *options.evaluator : thread_evaluator),
      journal(files.journal, parameters.size(), objective.value_count(), options.resume) {}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long total = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60,
                total % 60);
  return buffer;
}

Evaluation finite_or_worst(Evaluation values, std::size_t objective_count) {
  constexpr double worst = std::numeric_limits<double>::max();
  for (std::size_t k = 0; k < objective_count && k < values.size(); ++k) {
    if (!std::isfinite(values[k])) values[k] = worst;
  }
  return values;
}

std::vector<Evaluation> evaluate_journalled(const Objective& objective, BatchEvaluator& evaluator,
                                            EvaluationJournal& journal,
                                            const std::vector<std::vector<double>>& xs,
                                            std::atomic<unsigned long long>& computed) {
  const std::size_t objective_count = objective.objective_count();
  const std::size_t value_count = objective.value_count();
  std::vector<Evaluation> values(xs.size());
  std::vector<std::vector<double>> pending_x;
  std::vector<std::size_t> pending_index;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (auto recorded = journal.find(xs[i])) {
      values[i] = std::move(*recorded);
    } else {
      pending_x.push_back(xs[i]);
      pending_index.push_back(i);
    }
  }
  evaluator.evaluate(objective, pending_x, [&](std::size_t k, const Evaluation& raw) {
    if (raw.size() != value_count) {
      throw std::runtime_error("the objective returned " + std::to_string(raw.size()) +
                               " values, expected " + std::to_string(value_count));
    }
    Evaluation f = finite_or_worst(raw, objective_count);
    journal.append(pending_x[k], f);
    computed.fetch_add(1);
    values[pending_index[k]] = std::move(f);
  });
  return values;
}

std::vector<std::size_t> order_by_first_objective(const std::vector<Evaluation>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a][0] < values[b][0]; });
  return order;
}

ProgressReporter::ProgressReporter(const RunOptions& options, const RunFiles& files,
                                   unsigned generations, std::vector<std::string> value_names,
                                   std::size_t objective_count,
                                   const std::atomic<unsigned long long>& computed)
    : stream_(options.progress),
      log_(files.log, std::ios::app),
      progress_file_(files.progress),
      generations_(generations),
      value_names_(std::move(value_names)),
      objective_count_(objective_count),
      computed_(computed),
      start_seconds_(now_seconds()) {
  if (!std::filesystem::exists(progress_file_)) {
    std::string header = "generation,evaluations";
    for (const std::string& name : value_names_) header += "," + name;
    std::ofstream(progress_file_, std::ios::binary) << header << "\n";
  }
}

void ProgressReporter::note(const std::string& line) {
  log_ << line << "\n" << std::flush;
  if (stream_) *stream_ << "felis optimize: " << line << "\n" << std::flush;
}

void ProgressReporter::keep_rows_up_to(unsigned last_generation) {
  std::ifstream in(progress_file_, std::ios::binary);
  std::string kept, line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || (!line.empty() && std::stoul(line.substr(0, line.find(','))) <= last_generation))
      kept += line + "\n";
    header = false;
  }
  in.close();
  write_file_atomically(progress_file_, kept);
}

void ProgressReporter::clear_rows() {
  std::ifstream in(progress_file_, std::ios::binary);
  std::string header;
  std::getline(in, header);
  in.close();
  write_file_atomically(progress_file_, header + "\n");
}

void ProgressReporter::generation_done(unsigned generation, unsigned long long evaluations,
                                       unsigned long long remaining, const Evaluation& best,
                                       const std::string& extra) {
  std::string row = std::to_string(generation) + "," + std::to_string(evaluations);
  for (double value : best) row += "," + format_number(value);
  std::ofstream(progress_file_, std::ios::binary | std::ios::app) << row << "\n" << std::flush;

  const double elapsed = seconds();
  const double rate = elapsed > 0.0 ? static_cast<double>(computed_.load()) / elapsed : 0.0;
  std::ostringstream line;
  char number[64];
  std::snprintf(number, sizeof number, "%.1f", rate);
  line << "generation " << generation << "/" << generations_ << " | " << number
       << " evaluations/s | best";
  for (std::size_t k = 0; k < best.size() && k < value_names_.size(); ++k) {
    if (k == objective_count_) line << " |";
    std::snprintf(number, sizeof number, "%.6g", best[k]);
    line << " " << value_names_[k] << " " << number;
  }
  if (!extra.empty()) line << " | " << extra;
  line << " | ETA " << format_duration(rate > 0.0 ? static_cast<double>(remaining) / rate : -1.0);
  note(line.str());
}

double ProgressReporter::seconds() const { return now_seconds() - start_seconds_; }

}  // namespace felis::optimize
