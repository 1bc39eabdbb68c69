#include "engine/optimize/output_files.hpp"

#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "engine/common/csv.hpp"
#include "engine/common/number_text.hpp"

namespace felis::optimize {

std::string generation_file_name(unsigned generation) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "gen_%04u.csv", generation);
  return buffer;
}

std::string format_number(double value) { return number_text(value); }

std::string format_population_csv(const std::vector<std::string>& names,
                                  const std::vector<std::string>& value_names,
                                  const std::vector<std::vector<double>>& x,
                                  const std::vector<std::vector<double>>& values,
                                  const std::vector<std::size_t>& rank,
                                  const std::vector<std::size_t>& rows) {
  std::vector<std::size_t> order = rows;
  if (order.empty()) {
    order.resize(x.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
  }
  std::vector<std::string> fields = {"index"};
  fields.insert(fields.end(), names.begin(), names.end());
  fields.insert(fields.end(), value_names.begin(), value_names.end());
  fields.push_back("rank");
  std::string csv;
  append_csv_row(csv, fields);
  for (std::size_t i : order) {
    fields = {std::to_string(i)};
    for (double value : x[i]) fields.push_back(format_number(value));
    for (double value : values[i]) fields.push_back(format_number(value));
    fields.push_back(std::to_string(rank[i]));
    append_csv_row(csv, fields);
  }
  return csv;
}

}  // namespace felis::optimize
