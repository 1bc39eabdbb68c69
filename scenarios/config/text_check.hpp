// Whether a configuration file is text at all: a binary file given as a scenario gets "not a text
// file" at its first offending byte, rather than a YAML error that echoes raw bytes.
#pragma once

#include <optional>
#include <string>

#include "scenarios/config/config_error.hpp"

namespace felis::config {

/// Where `text` stops being UTF-8 text (a NUL or another control character than tab, newline and
/// carriage return, or a byte sequence that is not UTF-8), with a message naming the byte in
/// hex; nothing when it is text. Lines and columns are 1-based, columns counted in bytes.
struct NotText {
  SourceMark mark;
  std::string message;  // "not a text file: byte 0x89 is not UTF-8 text"
};
std::optional<NotText> find_non_text(const std::string& text);

}  // namespace felis::config
