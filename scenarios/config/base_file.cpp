#include "scenarios/config/base_file.hpp"

#include <string>
#include <utility>

namespace felis::config::detail {
namespace {

constexpr const char* kBaseKey = "base";

/// Records `node` and everything inside it as written in `source`.
void record_included(DocumentState& document, const YAML::Node& node,
                     const std::shared_ptr<const SourceFile>& source) {
  document.included.push_back({node, source});
  if (node.IsSequence()) {
    for (const YAML::Node& element : node) record_included(document, element, source);
  } else if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      record_included(document, it->first, source);
      record_included(document, it->second, source);
    }
  }
}

struct OwnEntry {
  YAML::Node key;
  YAML::Node value;
  bool placed = false;
};

/// Lays the mapping `over` (of the including file) onto the mapping `base` (of the base file), in
/// place: `over` keeps its identity and position. The base's keys come first, in the base's order,
/// then the keys only `over` has, in its order.
void merge_map(DocumentState& document, YAML::Node over, const YAML::Node& base,
               const std::shared_ptr<const SourceFile>& source) {
  std::vector<OwnEntry> own;
  for (auto it = over.begin(); it != over.end(); ++it) own.push_back({it->first, it->second});
  for (const OwnEntry& entry : own) over.remove(entry.key);
  for (auto it = base.begin(); it != base.end(); ++it) {
    const YAML::Node base_key = it->first;  // copies: it-> returns a temporary proxy
    const YAML::Node base_value = it->second;
    OwnEntry* mine = nullptr;
    for (OwnEntry& entry : own) {
      if (entry.key.Scalar() == base_key.Scalar()) mine = &entry;
    }
    if (!mine) {
      record_included(document, base_key, source);
      record_included(document, base_value, source);
      over.force_insert(base_key, base_value);
      continue;
    }
    if (mine->value.IsMap() && base_value.IsMap())
      merge_map(document, mine->value, base_value, source);
    over.force_insert(mine->key, mine->value);
    mine->placed = true;
  }
  for (const OwnEntry& entry : own) {
    if (!entry.placed) over.force_insert(entry.key, entry.value);
  }
}

std::string chain_text(const std::vector<std::filesystem::path>& chain,
                       const std::filesystem::path& last) {
  std::string text;
  for (const std::filesystem::path& file : chain) text += file.string() + " -> ";
  return text + last.string();
}

}  // namespace

void merge_base_file(DocumentState& document, const std::vector<std::filesystem::path>& chain) {
  if (!document.root.IsMap()) return;  // Document::root() reports a top level that is no mapping
  bool found = false;
  YAML::Node key;
  YAML::Node value;
  for (auto it = document.root.begin(); it != document.root.end(); ++it) {
    if (it->first.Scalar() == kBaseKey) {
      found = true;
      key.reset(it->first);
      value.reset(it->second);
    }
  }
  if (!found) return;
  const SourceMark key_mark = document.position_of(key, {1, 1});
  if (!value.IsScalar() || value.Scalar().empty()) {
    document.fail_at(value, key_mark, "expected the path of a base file, got " + describe(value));
  }
  const std::filesystem::path base_path = (document.directory / value.Scalar()).lexically_normal();
  std::vector<std::filesystem::path> including = chain;
  including.push_back(std::filesystem::weakly_canonical(document.file));
  const std::filesystem::path base_canonical = std::filesystem::weakly_canonical(base_path);
  for (const std::filesystem::path& file : including) {
    if (file == base_canonical) {
      document.fail_at(value, key_mark,
                       "base files form a cycle: " + chain_text(including, base_canonical));
    }
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(base_path, error)) {
    document.fail_at(value, key_mark, "base file not found: " + base_path.string());
  }
  std::shared_ptr<DocumentState> base = load_document_state(base_path, including);
  if (!base->root.IsNull() && !base->root.IsMap()) {
    base->fail_at(
        base->root, {1, 1},
        "expected a mapping of keys at the top level of a base file, got " + describe(base->root));
  }
  document.root.remove(key);
  // The base's own base files come first: they are the more specific origin of their nodes.
  document.included.insert(document.included.begin(), base->included.begin(), base->included.end());
  auto source = std::make_shared<const SourceFile>(SourceFile{base->file, base->directory});
  if (base->root.IsMap()) merge_map(document, document.root, base->root, source);
}

}  // namespace felis::config::detail
