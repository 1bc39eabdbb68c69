// The one way felis writes a double as text: the shortest text that reads back as the same
// double (std::to_chars), so every file holds the exact numbers and no digit more.
#pragma once

#include <string>

namespace felis {

/// "0.1", "1e-05", "2", "0.30000000000000004"; "nan", "inf", "-inf" for non-finite values.
std::string number_text(double value);

/// Appends number_text(value) to `out` without a temporary string (the CSV writers' inner loop).
void append_number_text(std::string& out, double value);

/// number_text() in YAML's spelling of the non-finite values (".nan", ".inf", "-.inf"), for a
/// YAML::Emitter or a YAML file.
std::string yaml_number_text(double value);

}  // namespace felis
