// Internal: what a Document and the MapReaders viewing it share. Only this layer includes it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scenarios/config/config_error.hpp"

namespace felis::config::detail {

/// A node that a `--set` override put into the tree. Its own yaml-cpp mark points into the
/// override text, so errors use the position of the node it replaced (or of the map it was added
/// to) and name the override.
struct OverrideOrigin {
  YAML::Node node;                  ///< The inserted node (identity compared with is()).
  SourceMark mark;                  ///< Position in the file to report.
  std::string file;                 ///< The file that position is in (a base file, maybe).
  std::string argument;             ///< The `--set` argument as typed, e.g. "duration=abc".
  std::filesystem::path path_base;  ///< Relative paths in this value resolve against this.
};

/// A file whose nodes were merged into a document through `base:` (see base_file.hpp).
struct SourceFile {
  std::string file;                 ///< The file name (used in messages).
  std::filesystem::path directory;  ///< Relative paths in its values resolve against this.
};

/// A node that came from a base file, with that file.
struct IncludedNode {
  YAML::Node node;                           ///< Identity compared with is().
  std::shared_ptr<const SourceFile> source;  ///< The file it was written in.
};

/// One parsed file, with its `base:` files merged in.
struct DocumentState {
  std::string file;                       ///< The file name as given (used in messages).
  std::filesystem::path directory;        ///< Relative paths in the file resolve against this.
  YAML::Node root;                        ///< The parsed top-level node.
  std::vector<OverrideOrigin> overrides;  ///< Nodes put in by apply_overrides().
  /// Nodes from base files, the deepest base first (the first match is the file it was written
  /// in). A node not listed is from `file`.
  std::vector<IncludedNode> included;

  /// The override that inserted `node`, if any.
  const OverrideOrigin* override_of(const YAML::Node& node) const;

  /// The file `node` was written in: a base file, or this document's own `file`.
  const std::string& file_of(const YAML::Node& node) const;
  /// Where relative paths written at `node` resolve: the directory of the file it was written in.
  const std::filesystem::path& directory_of(const YAML::Node& node) const;

  /// The 1-based position to report for `node`: its override's position; else `fallback` when
  /// the node is null or has no mark (yaml-cpp gives an empty value the mark of the *next* token,
  /// so callers pass the key's position as the fallback); else the node's own mark.
  SourceMark position_of(const YAML::Node& node, SourceMark fallback) const;

  /// Throws ConfigError at `node`; appends "(from --set ...)" when an override put it there.
  [[noreturn]] void fail_at(const YAML::Node& node, SourceMark fallback,
                            const std::string& message) const;
};

/// The reading state of one mapping: which keys the code asked for and which it consumed.
struct MapState {
  std::shared_ptr<const DocumentState> document;
  std::string file;                  ///< The file the map is in (its parent's when absent).
  YAML::Node node;                   ///< A map, or an invalid/null node for an absent map.
  SourceMark mark;                   ///< Where to report problems with the map as a whole.
  std::string name;                  ///< Dotted name for messages ("" for the top level).
  std::set<std::string> known_keys;  ///< Every key some getter asked for (present or not).
  std::set<std::string> read_keys;   ///< Present keys that were consumed.
  std::map<std::string, std::vector<std::shared_ptr<MapState>>> children;  ///< Nested readers.
};

/// Reads and parses a file, merging its `base:` chain. `chain`: the files that include this one,
/// outermost first (for cycle errors). Document::load() and parse() are these with an empty chain.
std::shared_ptr<DocumentState> load_document_state(const std::filesystem::path& file,
                                                   const std::vector<std::filesystem::path>& chain);
std::shared_ptr<DocumentState> parse_document_state(
    const std::string& text, const std::string& pretend_path,
    const std::vector<std::filesystem::path>& chain);

/// The 1-based position of a yaml-cpp mark, or nullopt for yaml-cpp's null mark.
std::optional<SourceMark> to_source_mark(const YAML::Mark& mark);

/// Short description of what a node holds, for "got ..." in messages: 'text', a mapping,
/// a sequence, nothing.
std::string describe(const YAML::Node& node);

}  // namespace felis::config::detail
