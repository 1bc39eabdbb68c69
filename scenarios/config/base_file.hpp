// `base: other.yaml` at the top level of a configuration file: the file reads as other.yaml with
// its own keys laid over it. Mappings merge key by key, recursively; any other value (a scalar, a
// sequence, an empty value) replaces the base's whole value. The path is relative to the file that
// names it, a base may itself have a base, and a cycle is an error at the `base:` that closes it.
// Nodes keep the file and line:col they were written in, so an error in a base value names the
// base file. Internal to this layer: Document::load() and parse() call it.
#pragma once

#include <filesystem>
#include <vector>

#include "scenarios/config/document_state.hpp"

namespace felis::config::detail {

/// Merges the base file named by `document`'s top-level `base` key (if any) into its root and
/// removes the key. `chain`: the files that include `document`, outermost first.
void merge_base_file(DocumentState& document, const std::vector<std::filesystem::path>& chain);

}  // namespace felis::config::detail
