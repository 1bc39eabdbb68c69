#include "scenarios/config/scalar_syntax.hpp"

#include <charconv>
#include <limits>
#include <regex>

namespace felis::config {
namespace {

const std::regex& nan_pattern() {  // function-local: safe from static init order
  static const std::regex pattern(R"(\.(nan|NaN|NAN))");
  return pattern;
}
const std::regex& infinity_pattern() {  // function-local: safe from static init order
  static const std::regex pattern(R"([-+]?\.(inf|Inf|INF))");
  return pattern;
}
const std::regex& decimal_pattern() {  // function-local: safe from static init order
  static const std::regex pattern(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  return pattern;
}
const std::regex& integer_pattern() {  // function-local: safe from static init order
  static const std::regex pattern(R"([-+]?[0-9]+)");
  return pattern;
}

bool matches(const std::string& text, const std::regex& pattern) {
  return std::regex_match(text, pattern);
}

/// from_chars does not take a leading '+'; YAML does.
const char* skip_plus(const std::string& text) {
  return text.c_str() + (!text.empty() && text[0] == '+' ? 1 : 0);
}

}  // namespace

std::optional<double> parse_yaml_number(const std::string& text) {
  if (matches(text, nan_pattern())) return std::numeric_limits<double>::quiet_NaN();
  if (matches(text, infinity_pattern())) {
    const double infinity = std::numeric_limits<double>::infinity();
    return text[0] == '-' ? -infinity : infinity;
  }
  if (!matches(text, decimal_pattern())) return std::nullopt;
  double value = 0.0;
  const char* begin = skip_plus(text);
  const char* end = text.c_str() + text.size();
  const auto result = std::from_chars(begin, end, value);
  if (result.ptr != end) return std::nullopt;
  // Out of range (e.g. 1e999) is reported as infinity, which the finite check then rejects.
  if (result.ec == std::errc::result_out_of_range) {
    const double infinity = std::numeric_limits<double>::infinity();
    return text[0] == '-' ? -infinity : infinity;
  }
  return value;
}

std::optional<long long> parse_yaml_integer(const std::string& text) {
  if (!matches(text, integer_pattern())) return std::nullopt;
  long long value = 0;
  const char* begin = skip_plus(text);
  const char* end = text.c_str() + text.size();
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::optional<bool> parse_yaml_boolean(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

}  // namespace felis::config
