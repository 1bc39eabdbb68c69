// Command-line overrides: `--set dotted.key=value` applied to a parsed Document before it is read,
// so an overridden value goes through exactly the same checks as one written in the file.
#pragma once

#include <string>
#include <vector>

#include "scenarios/config/document.hpp"

namespace felis::config {

/// Where a relative path given with --set (e.g. `--set controller.params=other.yaml`) resolves.
enum class OverridePathBase {
  working_directory,  ///< Against the current directory, as a shell user expects (default).
  document_directory  ///< Against the directory of the document being overridden.
};

/// Applies each `key.path=value` in order (a later one wins). The value is parsed as YAML, so
/// `20`, `0.6`, `true`, `other.yaml` and `[1, 2, 3]` mean what they would in the file. A path
/// segment that is a decimal number indexes a sequence (`legs.0.gain=2`).
///
/// Errors (ConfigError, naming the override):
///  - a malformed argument or a YAML syntax error in the value: file "<command line>", line 1,
///    column within the argument;
///  - an intermediate key that does not exist, or a path through a scalar or sequence: at that
///    node (or the map that lacks the key) in the document. A new last key may be added to an
///    existing map; it is then validated like any key (finish() rejects it if unknown).
/// Call before Document::root().
void apply_overrides(Document& document, const std::vector<std::string>& set_arguments,
                     OverridePathBase path_base = OverridePathBase::working_directory);

/// `--set` arguments split by whether they reach into a file that `key` names: with key "model",
/// `model.torso.mass=4.4` is nested (it edits the model file), `model=other.yaml` and
/// `duration=5` are the document's own.
struct OverrideSplit {
  std::vector<std::string> own;     ///< For the document itself (apply_overrides()).
  std::vector<std::string> nested;  ///< For the named file (apply_nested_overrides()).
};
OverrideSplit split_overrides(const std::vector<std::string>& set_arguments,
                              const std::string& key);

/// Applies arguments `key.rest=value` (from split_overrides().nested) to the document that `key`
/// names, as `rest=value`. Messages quote the argument as typed and point into that document (or
/// the base file a value came from).
void apply_nested_overrides(Document& document, const std::vector<std::string>& set_arguments,
                            OverridePathBase path_base = OverridePathBase::working_directory);

}  // namespace felis::config
