#include "scenarios/config/document_state.hpp"

namespace felis::config::detail {

std::optional<SourceMark> to_source_mark(const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0 || mark.column < 0) return std::nullopt;
  return SourceMark{mark.line + 1, mark.column + 1};
}

const OverrideOrigin* DocumentState::override_of(const YAML::Node& node) const {
  if (!node.IsDefined()) return nullptr;
  for (const OverrideOrigin& origin : overrides) {
    if (origin.node.is(node)) return &origin;
  }
  return nullptr;
}

namespace {

const SourceFile* included_source(const DocumentState& document, const YAML::Node& node) {
  if (!node.IsDefined()) return nullptr;
  for (const IncludedNode& included : document.included) {
    if (included.node.is(node)) return included.source.get();
  }
  return nullptr;
}

}  // namespace

const std::string& DocumentState::file_of(const YAML::Node& node) const {
  const SourceFile* source = included_source(*this, node);
  return source ? source->file : file;
}

const std::filesystem::path& DocumentState::directory_of(const YAML::Node& node) const {
  const SourceFile* source = included_source(*this, node);
  return source ? source->directory : directory;
}

SourceMark DocumentState::position_of(const YAML::Node& node, SourceMark fallback) const {
  if (const OverrideOrigin* origin = override_of(node)) return origin->mark;
  if (!node.IsDefined() || node.IsNull()) return fallback;
  return to_source_mark(node.Mark()).value_or(fallback);
}

void DocumentState::fail_at(const YAML::Node& node, SourceMark fallback,
                            const std::string& message) const {
  if (const OverrideOrigin* origin = override_of(node)) {
    throw ConfigError(origin->file, origin->mark,
                      message + " (from --set " + origin->argument + ")");
  }
  throw ConfigError(file_of(node), position_of(node, fallback), message);
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  const bool quoted = node.Tag() == "!";
  return std::string(quoted ? "the quoted string '" : "'") + node.Scalar() + "'";
}

}  // namespace felis::config::detail
