#include "scenarios/figures_metrics.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/common/number_text.hpp"

namespace felis::scenarios {

namespace {

void flatten(const YAML::Node& node, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      for (const auto& entry : node)
        flatten(entry.second,
                prefix.empty() ? entry.first.as<std::string>()
                               : prefix + "." + entry.first.as<std::string>(),
                out);
      break;
    case YAML::NodeType::Sequence:
      for (std::size_t i = 0; i < node.size(); ++i)
        flatten(node[i], prefix + "." + std::to_string(i), out);
      break;
    case YAML::NodeType::Scalar:
      out[prefix] = node.Scalar();
      break;
    default:
      out[prefix] = "";
      break;
  }
}

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

bool is_tolerance_key(const std::string& key) { return key.rfind("check_tolerance", 0) == 0; }

}  // namespace

std::map<std::string, std::string> flatten_yaml_file(const std::filesystem::path& file) {
  std::map<std::string, std::string> out;
  try {
    flatten(YAML::LoadFile(file.string()), "", out);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("cannot read metrics " + file.string() + ": " + e.what());
  }
  return out;
}

MetricTolerance stored_tolerance(const std::map<std::string, std::string>& metrics,
                                 MetricTolerance fallback) {
  double value = 0.0;
  if (auto it = metrics.find("check_tolerance.relative");
      it != metrics.end() && parse_number(it->second, value))
    fallback.relative = value;
  if (auto it = metrics.find("check_tolerance.absolute");
      it != metrics.end() && parse_number(it->second, value))
    fallback.absolute = value;
  return fallback;
}

std::vector<std::string> compare_metrics(const std::map<std::string, std::string>& committed,
                                         const std::map<std::string, std::string>& fresh,
                                         const MetricTolerance& tolerance) {
  std::vector<std::string> differences;
  for (const auto& [key, committed_value] : committed) {
    if (is_tolerance_key(key)) continue;
    const auto found = fresh.find(key);
    if (found == fresh.end()) {
      differences.push_back(key + ": in the committed metrics (" + committed_value +
                            ") but not in the fresh ones");
      continue;
    }
    double expected = 0.0, actual = 0.0;
    if (parse_number(committed_value, expected) && parse_number(found->second, actual)) {
      const double allowed = tolerance.absolute + tolerance.relative * std::fabs(expected);
      if (std::fabs(actual - expected) > allowed)
        differences.push_back(key + ": committed " + committed_value + ", now " + found->second +
                              " (difference " + number_text(std::fabs(actual - expected)) +
                              " > allowed " + number_text(allowed) + ")");
    } else if (committed_value != found->second) {
      differences.push_back(key + ": committed '" + committed_value + "', now '" + found->second +
                            "'");
    }
  }
  for (const auto& [key, fresh_value] : fresh)
    if (!is_tolerance_key(key) && committed.find(key) == committed.end())
      differences.push_back(key + ": new (" + fresh_value + "), not in the committed metrics");
  return differences;
}

}  // namespace felis::scenarios
