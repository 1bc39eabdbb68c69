#include "scenarios/yaml_text.hpp"

#include <algorithm>
#include <cctype>

#include "engine/common/number_text.hpp"

namespace felis::scenarios {
namespace {

bool needs_quotes(const std::string& text) {
  if (text.empty() || !std::isalpha(static_cast<unsigned char>(text[0]))) return true;
  for (char c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.' &&
        c != '/')
      return true;
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* word : {"true", "false", "yes", "no", "on", "off", "y", "n", "null"})
    if (lower == word) return true;
  return false;
}

}  // namespace

void emit_string(YAML::Emitter& out, const std::string& text) {
  if (needs_quotes(text)) out << YAML::DoubleQuoted;
  out << text;
}

void emit_number(YAML::Emitter& out, double value) { out << yaml_number_text(value); }

std::string emitted_text(const YAML::Emitter& out) { return std::string(out.c_str()) + "\n"; }

}  // namespace felis::scenarios
