// Turning a yaml-cpp ParserException into a useful position and message.
#pragma once

#include <string>

#include "scenarios/config/config_error.hpp"

namespace felis::config {

struct SyntaxErrorReport {
  SourceMark mark;      ///< 1-based position to report.
  std::string message;  ///< "YAML syntax error: ..." text.
};

/// 1-based line and column of byte offset `offset` in `text` (clamped to the end of the text).
SourceMark position_of_offset(const std::string& text, int offset);

/// Where to report a parse failure yaml-cpp detected at byte `offset` with message `what`.
/// yaml-cpp's line/column are unreliable at the end of a file, so the position is recomputed from
/// the offset. For an unclosed flow sequence or mapping ("end of sequence flow not found"), which
/// yaml-cpp notices only where the text runs out, the report points at the unclosed '[' or '{'
/// when a simple scan (skipping comments and quoted strings) finds it.
SyntaxErrorReport locate_syntax_error(const std::string& text, int offset, const std::string& what);

}  // namespace felis::config
