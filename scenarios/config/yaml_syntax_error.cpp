#include "scenarios/config/yaml_syntax_error.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace felis::config {
namespace {

/// Whether position `i` can start a token (a quoted scalar, a flow collection or a comment).
bool at_token_start(const std::string& text, std::size_t i) {
  if (i == 0) return true;
  const char previous = text[i - 1];
  return previous == ' ' || previous == '\t' || previous == '\n' || previous == '\r' ||
         previous == '[' || previous == '{' || previous == ',';
}

/// Byte offset of the innermost flow bracket that is never closed, if the scan finds one.
std::optional<std::size_t> unclosed_bracket(const std::string& text, char opening) {
  struct Open {
    char bracket;
    std::size_t offset;
  };
  std::vector<Open> open;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '#' && at_token_start(text, i)) {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if ((c == '"' || c == '\'') && at_token_start(text, i)) {
      ++i;
      while (i < text.size()) {
        if (c == '"' && text[i] == '\\') {
          i += 2;
          continue;
        }
        if (text[i] == c) {
          if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {  // '' inside '...'
            i += 2;
            continue;
          }
          break;
        }
        ++i;
      }
      ++i;
      continue;
    }
    if ((c == '[' || c == '{') && (at_token_start(text, i) || (i > 0 && text[i - 1] == ':'))) {
      open.push_back({c, i});
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
    ++i;
  }
  if (open.empty() || open.back().bracket != opening) return std::nullopt;
  return open.back().offset;
}

}  // namespace

SourceMark position_of_offset(const std::string& text, int offset) {
  const std::size_t end = std::min(text.size(), static_cast<std::size_t>(std::max(0, offset)));
  SourceMark mark{1, 1};
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++mark.line;
      mark.column = 1;
    } else {
      ++mark.column;
    }
  }
  return mark;
}

SyntaxErrorReport locate_syntax_error(const std::string& text, int offset,
                                      const std::string& what) {
  const std::string prefix = "YAML syntax error: ";
  const bool sequence = what.find("end of sequence flow not found") != std::string::npos;
  const bool mapping = what.find("end of map flow not found") != std::string::npos;
  if (sequence || mapping) {
    const char opening = sequence ? '[' : '{';
    if (const auto bracket = unclosed_bracket(text, opening)) {
      const char closing = sequence ? ']' : '}';
      return {position_of_offset(text, static_cast<int>(*bracket)),
              prefix + "'" + std::string(1, opening) + "' is never closed (expected '" +
                  std::string(1, closing) + "')"};
    }
  }
  return {position_of_offset(text, offset), prefix + what};
}

}  // namespace felis::config
