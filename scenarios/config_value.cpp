#include "scenarios/config_value.hpp"

#include <yaml-cpp/yaml.h>

#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"

namespace felis::scenarios {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> segments;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key.find('.', begin);
    segments.push_back(key.substr(begin, dot == std::string::npos ? dot : dot - begin));
    if (dot == std::string::npos) return segments;
    begin = dot + 1;
  }
}

std::string value_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

/// Follows `segments[first..]` through nested mappings of `root`.
std::string value_in(config::MapReader root, const std::vector<std::string>& segments,
                     std::size_t first) {
  config::MapReader map = root;
  for (std::size_t i = first; i + 1 < segments.size(); ++i) map = map.map(segments[i]);
  const std::string& last = segments.back();
  if (!map.has(last)) {
    map.fail("no key '" + last + "'" + (map.name().empty() ? "" : " in '" + map.name() + "'"));
  }
  return value_text(map.node()[last]);
}

}  // namespace

std::string config_value(const std::filesystem::path& file,
                         const std::vector<std::string>& overrides, const std::string& key) {
  const std::vector<std::string> segments = split_key(key);
  for (const std::string& segment : segments) {
    if (segment.empty()) {
      throw config::ConfigError("<command line>", 1, 1,
                                "--get " + key + ": expected a key before '.' or at the end");
    }
  }
  config::Document doc = config::Document::load(file);
  const config::OverrideSplit split = config::split_overrides(overrides, "model");
  config::apply_overrides(doc, split.own);
  config::MapReader root = doc.root();
  // `--set model.<path>` overrides change only values inside the model.
  if (segments.size() == 1 || segments[0] != "model") return value_in(root, segments, 0);
  config::Document model = config::Document::load(root.path("model"));
  config::apply_nested_overrides(model, split.nested);
  return value_in(model.root(), segments, 1);
}

}  // namespace felis::scenarios
