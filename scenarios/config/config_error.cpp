#include "scenarios/config/config_error.hpp"

#include <utility>

namespace felis::config {
namespace {

std::string compose(const std::string& file, int line, int column, const std::string& message) {
  if (line <= 0) return file + ": error: " + message;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message;
}

}  // namespace

ConfigError::ConfigError(std::string file_name, int line_number, int column_number,
                         std::string what_failed)
    : std::runtime_error(compose(file_name, line_number, column_number, what_failed)),
      file(std::move(file_name)),
      line(line_number),
      column(column_number),
      message(std::move(what_failed)) {}

ConfigError::ConfigError(std::string file_name, SourceMark where, std::string what_failed)
    : ConfigError(std::move(file_name), where.line, where.column, std::move(what_failed)) {}

std::string format_error(const ConfigError& error) { return error.what(); }

}  // namespace felis::config
