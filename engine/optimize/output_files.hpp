// The optimiser's files: atomic writes and the CSV tables (generations/gen_NNNN.csv, pareto.csv).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace felis::optimize {

/// Writes `content` to `file` atomically: a temporary file in the same folder is written, flushed
/// to disk (fsync) and renamed over `file`, so a reader (or a run killed at any moment) sees either
/// the old file or the new one, never a part. Creates missing parent folders. Throws
/// std::runtime_error on failure.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// "gen_0003.csv" for generation 3 (generation 0 is the initial population).
std::string generation_file_name(unsigned generation);

/// A number as CSV text: shortest form that reads back to the same double ("%.17g").
std::string format_number(double value);

/// One row per individual, in population order:
///   index,<name_1>,...,<name_n>,F1,F2,rank
/// `rows` selects and orders the individuals written (all of them when empty).
std::string format_population_csv(const std::vector<std::string>& names,
                                  const std::vector<std::vector<double>>& x,
                                  const std::vector<std::array<double, 2>>& f,
                                  const std::vector<std::size_t>& rank,
                                  const std::vector<std::size_t>& rows = {});

}  // namespace felis::optimize
