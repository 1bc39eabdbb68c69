#include "scenarios/config/overrides.hpp"

#include "scenarios/config/closest_name.hpp"
#include "scenarios/config/document_state.hpp"
#include "scenarios/config/scalar_syntax.hpp"
#include "scenarios/config/yaml_syntax_error.hpp"

namespace felis::config {
namespace {

const char* const kCommandLine = "<command line>";

struct ParsedArgument {
  std::vector<std::string> segments;
  YAML::Node value;
};

[[noreturn]] void fail_argument(const std::string& argument, int column,
                                const std::string& message) {
  throw ConfigError(kCommandLine, 1, column, "--set " + argument + ": " + message);
}

ParsedArgument parse_argument(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos) fail_argument(argument, 1, "expected key=value");
  const std::string key = argument.substr(0, equals);
  ParsedArgument parsed;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string segment = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (segment.empty()) {
      fail_argument(argument, static_cast<int>(start) + 1, "expected a key before '.' or '='");
    }
    parsed.segments.push_back(segment);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const std::string text = argument.substr(equals + 1);
  try {
    parsed.value = YAML::Load(text);
  } catch (const YAML::ParserException& exception) {
    const SyntaxErrorReport report = locate_syntax_error(text, exception.mark.pos, exception.msg);
    fail_argument(argument, static_cast<int>(equals) + 1 + report.mark.column, report.message);
  }
  return parsed;
}

/// Records `node` and everything inside it as coming from this override.
void record_origin(detail::DocumentState& document, const YAML::Node& node,
                   const detail::OverrideOrigin& origin) {
  detail::OverrideOrigin copy = origin;
  copy.node = node;
  document.overrides.push_back(copy);
  if (node.IsSequence()) {
    for (const YAML::Node& element : node) record_origin(document, element, origin);
  } else if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      record_origin(document, it->first, origin);
      record_origin(document, it->second, origin);
    }
  }
}

std::string dotted(const std::vector<std::string>& segments, std::size_t count) {
  std::string text;
  for (std::size_t i = 0; i < count; ++i) text += (i > 0 ? "." : "") + segments[i];
  return text;
}

/// Position of a map entry's value (its key for an empty value), for messages.
SourceMark value_position(const detail::DocumentState& document, const YAML::Node& key,
                          const YAML::Node& value, SourceMark fallback) {
  return document.position_of(value, document.position_of(key, fallback));
}

/// `skip_segments`: leading key segments that named this document from another one ("model").
void apply_one(detail::DocumentState& document, const std::string& argument,
               const std::filesystem::path& path_base, std::size_t skip_segments) {
  ParsedArgument parsed = parse_argument(argument);
  if (parsed.segments.size() <= skip_segments) {
    fail_argument(argument, 1,
                  "expected a key inside '" + dotted(parsed.segments, skip_segments) + "'");
  }
  parsed.segments.erase(parsed.segments.begin(),
                        parsed.segments.begin() + static_cast<std::ptrdiff_t>(skip_segments));
  const std::string prefix = "--set " + argument + ": ";
  if (document.root.IsNull()) document.root.reset(YAML::Node(YAML::NodeType::Map));
  // Note: YAML::Node::operator= writes through to the tree; reset() rebinds a handle.
  YAML::Node container = document.root;
  SourceMark container_mark = document.position_of(container, {1, 1});
  for (std::size_t i = 0; i < parsed.segments.size(); ++i) {
    const std::string& segment = parsed.segments[i];
    const bool last = i + 1 == parsed.segments.size();
    const std::string where =
        i == 0 ? std::string("the top level") : "'" + dotted(parsed.segments, i) + "'";
    detail::OverrideOrigin origin{YAML::Node(), container_mark, document.file_of(container),
                                  argument, path_base};
    if (container.IsSequence()) {
      const std::optional<long long> index = parse_yaml_integer(segment);
      if (!index || *index < 0 || static_cast<std::size_t>(*index) >= container.size()) {
        document.fail_at(container, container_mark,
                         prefix + "expected an index 0.." + std::to_string(container.size()) +
                             " into the sequence " + where + ", got '" + segment + "'");
      }
      YAML::Node element = container[static_cast<std::size_t>(*index)];
      const SourceMark element_mark = document.position_of(element, container_mark);
      if (last) {
        origin.mark = element_mark;
        origin.file = document.file_of(element);
        element = parsed.value;
        record_origin(document, parsed.value, origin);
        return;
      }
      container.reset(element);
      container_mark = element_mark;
      continue;
    }
    if (!container.IsMap()) {
      document.fail_at(
          container, container_mark,
          prefix + where + " is not a mapping, it holds " + detail::describe(container));
    }
    bool found = false;
    YAML::Node found_key;
    YAML::Node found_value;
    std::vector<std::string> existing;
    for (auto it = container.begin(); it != container.end(); ++it) {
      existing.push_back(it->first.Scalar());
      if (it->first.Scalar() == segment) {
        found = true;
        found_key.reset(it->first);
        found_value.reset(it->second);
      }
    }
    if (last) {
      if (found) {
        origin.mark = value_position(document, found_key, found_value, container_mark);
        origin.file = document.file_of(found_key);
      }
      container[segment] = parsed.value;
      record_origin(document, parsed.value, origin);
      if (!found) {  // a new key: finish() reports it at the map if unknown
        for (auto it = container.begin(); it != container.end(); ++it) {
          if (it->first.Scalar() == segment) record_origin(document, it->first, origin);
        }
      }
      return;
    }
    if (!found) {
      std::string message = prefix + "no key '" + segment + "' in " + where;
      if (const auto suggestion = closest_name(segment, existing)) {
        message += " (did you mean '" + *suggestion + "'?)";
      }
      document.fail_at(container, container_mark, message);
    }
    container_mark = value_position(document, found_key, found_value, container_mark);
    container.reset(found_value);
  }
}

}  // namespace

void apply_overrides(Document& document, const std::vector<std::string>& set_arguments,
                     OverridePathBase path_base) {
  detail::DocumentState& state = document.state();
  const std::filesystem::path base = path_base == OverridePathBase::working_directory
                                         ? std::filesystem::current_path()
                                         : state.directory;
  for (const std::string& argument : set_arguments) apply_one(state, argument, base, 0);
}

bool names_nested_document(const std::string& argument, const std::string& key) {
  return argument.rfind(key + ".", 0) == 0;
}

OverrideSplit split_overrides(const std::vector<std::string>& set_arguments,
                              const std::string& key) {
  OverrideSplit split;
  for (const std::string& argument : set_arguments) {
    (names_nested_document(argument, key) ? split.nested : split.own).push_back(argument);
  }
  return split;
}

void apply_nested_overrides(Document& document, const std::vector<std::string>& set_arguments,
                            OverridePathBase path_base) {
  detail::DocumentState& state = document.state();
  const std::filesystem::path base = path_base == OverridePathBase::working_directory
                                         ? std::filesystem::current_path()
                                         : state.directory;
  for (const std::string& argument : set_arguments) apply_one(state, argument, base, 1);
}

}  // namespace felis::config
