// The optimiser's files: atomic writes and the CSV tables (generations/gen_NNNN.csv, pareto.csv).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/common/atomic_file.hpp"

namespace felis::optimize {

// Atomic text output (engine/common/atomic_file.hpp).
using felis::write_file_atomically;

/// "gen_0003.csv" for generation 3 (generation 0 is the initial population).
std::string generation_file_name(unsigned generation);

/// A number as CSV text: number_text() (engine/common/number_text.hpp).
std::string format_number(double value);

/// One row per individual, in population order:
///   index,<name_1>,...,<name_n>,<value_name_1>,...,<value_name_m>,rank
/// (the values: the objectives, e.g. F1,F2 or cost, then the measures). `rows` selects and orders
/// the individuals written (all of them when empty).
std::string format_population_csv(const std::vector<std::string>& names,
                                  const std::vector<std::string>& value_names,
                                  const std::vector<std::vector<double>>& x,
                                  const std::vector<std::vector<double>>& values,
                                  const std::vector<std::size_t>& rank,
                                  const std::vector<std::size_t>& rows = {});

}  // namespace felis::optimize
