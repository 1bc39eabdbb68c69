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

SourceMark DocumentState::position_of(const YAML::Node& node, SourceMark fallback) const {
  if (const OverrideOrigin* origin = override_of(node)) return origin->mark;
  if (!node.IsDefined() || node.IsNull()) return fallback;
  return to_source_mark(node.Mark()).value_or(fallback);
}

void DocumentState::fail_at(const YAML::Node& node, SourceMark fallback,
                            const std::string& message) const {
  if (const OverrideOrigin* origin = override_of(node)) {
    throw ConfigError(file, origin->mark, message + " (from --set " + origin->argument + ")");
  }
  throw ConfigError(file, position_of(node, fallback), message);
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  const bool quoted = node.Tag() == "!";
  return std::string(quoted ? "the quoted string '" : "'") + node.Scalar() + "'";
}

}  // namespace felis::config::detail
