// Helpers for the YAML files felis writes (summary.yaml, metrics.yaml, ...), all through
// YAML::Emitter, so that any scenario name or path reads back as written.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace felis::scenarios {

/// Emits `text` as a string scalar that every YAML reader reads back as the same string:
/// double-quoted when a plain scalar would read as something else (a number, a bool, null:
/// "123", "yes", "~") or holds more than letters, digits, '_', '-', '.' and '/'. The emitter
/// quotes ':' and '#' itself, but not "123" or "yes".
void emit_string(YAML::Emitter& out, const std::string& text);

/// Emits a double as number_text() in YAML's spelling (.nan, .inf): exact, shortest.
void emit_number(YAML::Emitter& out, double value);

/// The emitter's text with a final newline.
std::string emitted_text(const YAML::Emitter& out);

}  // namespace felis::scenarios
