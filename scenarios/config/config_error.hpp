// ConfigError: the one exception type of the configuration layer. Every message names where the
// problem is, as `file:line:col: error: message` (1-based line and column), so an editor or a
// terminal can jump to it.
#pragma once

#include <stdexcept>
#include <string>

namespace felis::config {

/// A position in a configuration source. Both fields are 1-based; 0 means "no position"
/// (e.g. a file that could not be opened at all).
struct SourceMark {
  int line = 0;    ///< 1-based line number (0 = unknown), default 0.
  int column = 0;  ///< 1-based column number (0 = unknown), default 0.
};

/// Thrown for every configuration problem: syntax, type, range, unknown key, missing file.
/// `what()` is `file:line:col: error: message`, or `file: error: message` when line is 0.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file_name, int line_number, int column_number, std::string what_failed);
  ConfigError(std::string file_name, SourceMark where, std::string what_failed);

  std::string file;     ///< The file (or "<command line>") the problem is in.
  int line = 0;         ///< 1-based line of the offending node (0 = none).
  int column = 0;       ///< 1-based column of the offending node (0 = none).
  std::string message;  ///< What was expected, without the position prefix.
};

/// The text a user sees: `file:line:col: error: message` (same as `error.what()`).
std::string format_error(const ConfigError& error);

}  // namespace felis::config
