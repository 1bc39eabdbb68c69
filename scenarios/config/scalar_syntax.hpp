// Which YAML scalars are numbers, integers and booleans (YAML 1.2 core schema, decimal only).
// Plain-text helpers: they see the scalar's text, the caller has already rejected quoted scalars.
#pragma once

#include <optional>
#include <string>

namespace felis::config {

/// A YAML 1.2 core-schema number: `[-+]?(.d+|d+(.d*)?)([eE][-+]?d+)?`, `[-+]?.inf` and `.nan`
/// (also the `.Inf`/`.INF`/`.NaN`/`.NAN` spellings). Hexadecimal, octal and `1_000` are not
/// numbers. Returns nullopt for anything else (e.g. "abc", "true", "", "1.2.3").
std::optional<double> parse_yaml_number(const std::string& text);

/// A decimal integer `[-+]?d+` that fits in `long long`; nullopt otherwise (e.g. "2.5", "1e3").
std::optional<long long> parse_yaml_integer(const std::string& text);

/// `true`/`True`/`TRUE` or `false`/`False`/`FALSE` (YAML 1.2 core); not yes/no/on/off/1/0.
std::optional<bool> parse_yaml_boolean(const std::string& text);

}  // namespace felis::config
