// Document: one parsed YAML configuration file. Syntax errors, duplicate keys, several documents
// in one file and missing files are reported here as ConfigError (file:line:col).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/config/map_reader.hpp"

namespace felis::config {

namespace detail {
struct DocumentState;
}

class Document {
 public:
  /// Reads and parses a file. "file not found: <path>" (no line) if it cannot be read.
  static Document load(const std::filesystem::path& file);
  /// Parses text as if it were the file `pretend_path` (used in messages; relative paths in the
  /// text resolve against its directory).
  static Document parse(const std::string& text, const std::string& pretend_path);

  /// The top-level mapping (an empty file reads as an empty mapping). Every call returns a view
  /// of the same reading state, so root().finish() sees keys read through any earlier root().
  /// Throws if the top level is a sequence or a scalar.
  MapReader root() const;

  const std::string& file() const;                 ///< The file name as given.
  const std::filesystem::path& directory() const;  ///< Where its relative paths resolve.

  /// Internal state, for apply_overrides() and this layer's tests.
  detail::DocumentState& state();

 private:
  explicit Document(std::shared_ptr<detail::DocumentState> state);

  std::shared_ptr<detail::DocumentState> state_;
  mutable std::shared_ptr<detail::MapState> root_state_;
};

}  // namespace felis::config
