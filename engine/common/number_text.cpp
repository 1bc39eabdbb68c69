#include "engine/common/number_text.hpp"

#include <charconv>
#include <cmath>

namespace felis {

void append_number_text(std::string& out, double value) {
  char buffer[32];  // the longest shortest double ("-2.2250738585072014e-308") is 24 chars
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.append(buffer, end);
}

std::string number_text(double value) {
  std::string text;
  append_number_text(text, value);
  return text;
}

std::string yaml_number_text(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return number_text(value);
}

}  // namespace felis
