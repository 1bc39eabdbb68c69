#include "scenarios/config/document.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "scenarios/config/base_file.hpp"
#include "scenarios/config/document_state.hpp"
#include "scenarios/config/file_snapshot.hpp"
#include "scenarios/config/text_check.hpp"
#include "scenarios/config/yaml_syntax_error.hpp"

namespace felis::config {
namespace {

constexpr int kMaximumNesting = 256;

/// Rejects keys that are not scalars and keys that appear twice in one mapping (yaml-cpp keeps
/// both and would silently read the first).
void check_keys(const detail::DocumentState& document, const YAML::Node& node, int depth) {
  if (depth > kMaximumNesting) {
    document.fail_at(node, {1, 1}, "nesting deeper than " + std::to_string(kMaximumNesting));
  }
  if (node.IsSequence()) {
    for (const YAML::Node& element : node) check_keys(document, element, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, SourceMark> first_seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: it-> returns a temporary proxy
    const SourceMark key_mark = document.position_of(key, {1, 1});
    if (!key.IsScalar()) {
      document.fail_at(key, key_mark, "expected a plain key, got " + detail::describe(key));
    }
    const auto [previous, inserted] = first_seen.emplace(key.Scalar(), key_mark);
    if (!inserted) {
      document.fail_at(key, key_mark,
                       "duplicate key '" + key.Scalar() + "' (first given at line " +
                           std::to_string(previous->second.line) + ")");
    }
    check_keys(document, it->second, depth + 1);
  }
}

}  // namespace

namespace detail {

std::shared_ptr<DocumentState> load_document_state(
    const std::filesystem::path& file, const std::vector<std::filesystem::path>& chain) {
  const std::string name = file.string();
  // A snapshot scope on this thread (file_snapshot.hpp) serves the text it recorded.
  if (const std::string* recorded = snapshot_text(file))
    return parse_document_state(*recorded, name, chain);
  std::error_code error;
  if (!std::filesystem::exists(file, error)) {
    throw ConfigError(name, 0, 0, "file not found: " + name);
  }
  if (std::filesystem::is_directory(file, error)) {
    throw ConfigError(name, 0, 0, "expected a file, got a directory: " + name);
  }
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw ConfigError(name, 0, 0, "cannot read file: " + name);
  std::ostringstream text;
  text << stream.rdbuf();
  snapshot_store(file, text.str());
  return parse_document_state(text.str(), name, chain);
}

std::shared_ptr<DocumentState> parse_document_state(
    const std::string& text, const std::string& pretend_path,
    const std::vector<std::filesystem::path>& chain) {
  if (const auto not_text = find_non_text(text))
    throw ConfigError(pretend_path, not_text->mark, not_text->message);
  auto state = std::make_shared<DocumentState>();
  state->file = pretend_path;
  state->directory = std::filesystem::path(pretend_path).parent_path();
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& exception) {
    const SyntaxErrorReport report = locate_syntax_error(text, exception.mark.pos, exception.msg);
    throw ConfigError(pretend_path, report.mark, report.message);
  }
  if (documents.size() > 1) {
    state->fail_at(documents[1], {1, 1},
                   "expected one YAML document, found a second one ('---' starts it)");
  }
  state->root.reset(documents.empty() ? YAML::Node(YAML::NodeType::Null) : documents.front());
  check_keys(*state, state->root, 0);
  merge_base_file(*state, chain);
  return state;
}

}  // namespace detail

Document::Document(std::shared_ptr<detail::DocumentState> state) : state_(std::move(state)) {}

Document Document::load(const std::filesystem::path& file) {
  return Document(detail::load_document_state(file, {}));
}

Document Document::parse(const std::string& text, const std::string& pretend_path) {
  return Document(detail::parse_document_state(text, pretend_path, {}));
}

MapReader Document::root() const {
  if (!root_state_) {
    const YAML::Node& root = state_->root;
    if (!root.IsNull() && !root.IsMap()) {
      state_->fail_at(root, {1, 1},
                      "expected a mapping of keys at the top level, got " + detail::describe(root));
    }
    root_state_ = std::make_shared<detail::MapState>();
    root_state_->document = state_;
    root_state_->file = state_->file;
    root_state_->node.reset(root);
    root_state_->mark = state_->position_of(root, {1, 1});
  }
  return MapReader(root_state_);
}

const std::string& Document::file() const { return state_->file; }

const std::filesystem::path& Document::directory() const { return state_->directory; }

detail::DocumentState& Document::state() { return *state_; }

}  // namespace felis::config
