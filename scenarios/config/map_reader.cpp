#include "scenarios/config/map_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/common/number_text.hpp"
#include "scenarios/config/closest_name.hpp"
#include "scenarios/config/document_state.hpp"
#include "scenarios/config/scalar_syntax.hpp"

namespace felis::config {
namespace {

/// Shortest text that reads back as the same double ("0.5", "1e-06", "2").
std::string format_number(double value) { return number_text(value); }

struct Entry {
  YAML::Node key;
  YAML::Node value;
};

std::optional<Entry> find_entry(const YAML::Node& map, const std::string& key) {
  if (!map.IsDefined() || !map.IsMap()) return std::nullopt;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return Entry{it->first, it->second};
  }
  return std::nullopt;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ", ";
    text += "'" + names[i] + "'";
  }
  return text;
}

std::string child_name(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// The checks every scalar getter shares, for one value node.
class ValueCheck {
 public:
  ValueCheck(const detail::DocumentState& document, YAML::Node node, SourceMark fallback)
      : document_(document), node_(std::move(node)), fallback_(fallback) {}

  [[noreturn]] void fail(const std::string& message) const {
    document_.fail_at(node_, fallback_, message);
  }

  /// The scalar text, or an error naming `expected` ("a number", "true or false", ...).
  const std::string& scalar(const std::string& expected) const {
    if (!node_.IsScalar()) fail("expected " + expected + ", got " + detail::describe(node_));
    return node_.Scalar();
  }

  /// Text of a scalar that YAML does not read as a string (quoted scalars are strings).
  const std::string& unquoted_scalar(const std::string& expected) const {
    const std::string& text = scalar(expected);
    if (node_.Tag() == "!") fail("expected " + expected + ", got " + detail::describe(node_));
    return text;
  }

  double finite_number() const {
    const std::string& text = unquoted_scalar("a number");
    const std::optional<double> value = parse_yaml_number(text);
    if (!value) fail("expected a number, got " + detail::describe(node_));
    if (!std::isfinite(*value)) fail("expected a finite number, got " + text);
    return *value;
  }

  long long integer() const {
    const std::string& text = unquoted_scalar("an integer");
    const std::optional<long long> value = parse_yaml_integer(text);
    if (!value) fail("expected an integer, got " + detail::describe(node_));
    return *value;
  }

  const YAML::Node& node() const { return node_; }

 private:
  const detail::DocumentState& document_;
  YAML::Node node_;
  SourceMark fallback_;
};

}  // namespace

// ------------------------------------------------------------------------------------- Range ---

bool Range::contains(double value) const {
  const bool above_min = min_inclusive ? value >= min : value > min;
  const bool below_max = max_inclusive ? value <= max : value < max;
  return above_min && below_max;
}

std::string Range::describe(const std::string& name) const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  const std::string low_op = min_inclusive ? " <= " : " < ";
  const std::string high_op = max_inclusive ? " <= " : " < ";
  if (has_min && has_max) return format_number(min) + low_op + name + high_op + format_number(max);
  if (has_min) return name + (min_inclusive ? " >= " : " > ") + format_number(min);
  if (has_max) return name + high_op + format_number(max);
  return name + " finite";
}

// ----------------------------------------------------------------------------------- helpers ---

MapReader::MapReader(std::shared_ptr<detail::MapState> state) : state_(std::move(state)) {}

namespace {

/// Looks a key up, recording it as known; marks it read when present.
std::optional<Entry> take(detail::MapState& state, const std::string& key) {
  state.known_keys.insert(key);
  std::optional<Entry> entry = find_entry(state.node, key);
  if (entry) state.read_keys.insert(key);
  return entry;
}

/// Throws at the map itself; an absent (optional) map reports at its parent, in its parent's file.
[[noreturn]] void fail_on_map(const detail::MapState& state, const std::string& message) {
  if (!state.node.IsDefined()) throw ConfigError(state.file, state.mark, message);
  state.document->fail_at(state.node, state.mark, message);
}

[[noreturn]] void fail_missing(const detail::MapState& state, const std::string& key) {
  std::string message = "missing required key '" + key + "'";
  if (!state.name.empty()) message += " in '" + state.name + "'";
  fail_on_map(state, message);
}

ValueCheck check_of(const detail::MapState& state, const Entry& entry) {
  const SourceMark key_mark = state.document->position_of(entry.key, state.mark);
  return ValueCheck(*state.document, entry.value, key_mark);
}

/// The entry for a required key, or a "missing required key" error at this map.
Entry require(detail::MapState& state, const std::string& key) {
  std::optional<Entry> entry = take(state, key);
  if (!entry) fail_missing(state, key);
  return *entry;
}

double checked_in_range(const ValueCheck& check, const std::string& key, double value,
                        const Range& range) {
  if (!range.contains(value)) {
    check.fail("expected " + range.describe(key) + ", got " + check.node().Scalar());
  }
  return value;
}

int checked_integer(const ValueCheck& check, const std::string& key, const Range& range) {
  const long long value = check.integer();
  Range limits = range;
  limits.min = std::max(limits.min, static_cast<double>(std::numeric_limits<int>::min()));
  limits.max = std::min(limits.max, static_cast<double>(std::numeric_limits<int>::max()));
  checked_in_range(check, key, static_cast<double>(value), limits);
  return static_cast<int>(value);
}

std::shared_ptr<detail::MapState> make_child(const detail::MapState& parent, YAML::Node node,
                                             SourceMark fallback, std::string name) {
  auto child = std::make_shared<detail::MapState>();
  child->document = parent.document;
  child->mark = parent.document->position_of(node, fallback);
  child->file = node.IsDefined() ? parent.document->file_of(node) : parent.file;
  child->node.reset(node);  // reset(): operator= would write through to the tree
  child->name = std::move(name);
  return child;
}

}  // namespace

// ----------------------------------------------------------------------------------- numbers ---

double MapReader::number(const std::string& key) { return number_in(key, Range{}); }

double MapReader::number(const std::string& key, double default_value) {
  return number_in(key, default_value, Range{});
}

double MapReader::number_in(const std::string& key, const Range& range) {
  const ValueCheck check = check_of(*state_, require(*state_, key));
  return checked_in_range(check, key, check.finite_number(), range);
}

double MapReader::number_in(const std::string& key, double default_value, const Range& range) {
  const std::optional<Entry> entry = take(*state_, key);
  if (!entry) return default_value;
  const ValueCheck check = check_of(*state_, *entry);
  return checked_in_range(check, key, check.finite_number(), range);
}

int MapReader::integer(const std::string& key) { return integer_in(key, Range{}); }

int MapReader::integer(const std::string& key, int default_value) {
  return integer_in(key, default_value, Range{});
}

int MapReader::integer_in(const std::string& key, const Range& range) {
  return checked_integer(check_of(*state_, require(*state_, key)), key, range);
}

int MapReader::integer_in(const std::string& key, int default_value, const Range& range) {
  const std::optional<Entry> entry = take(*state_, key);
  if (!entry) return default_value;
  return checked_integer(check_of(*state_, *entry), key, range);
}

// ------------------------------------------------------------------------- booleans, strings ---

namespace {

bool boolean_of(const ValueCheck& check) {
  const std::optional<bool> value = parse_yaml_boolean(check.unquoted_scalar("true or false"));
  if (!value) check.fail("expected true or false, got " + detail::describe(check.node()));
  return *value;
}

std::string choice_of(const ValueCheck& check, const std::vector<std::string>& options) {
  const std::string& text = check.scalar("one of " + quoted_list(options));
  if (std::find(options.begin(), options.end(), text) != options.end()) return text;
  std::string message = "expected one of " + quoted_list(options) + ", got '" + text + "'";
  if (const auto suggestion = closest_name(text, options)) {
    message += " (did you mean '" + *suggestion + "'?)";
  }
  check.fail(message);
}

}  // namespace

bool MapReader::boolean(const std::string& key) {
  return boolean_of(check_of(*state_, require(*state_, key)));
}

bool MapReader::boolean(const std::string& key, bool default_value) {
  const std::optional<Entry> entry = take(*state_, key);
  return entry ? boolean_of(check_of(*state_, *entry)) : default_value;
}

std::string MapReader::string(const std::string& key) {
  return check_of(*state_, require(*state_, key)).scalar("a string");
}

std::string MapReader::string(const std::string& key, const std::string& default_value) {
  const std::optional<Entry> entry = take(*state_, key);
  return entry ? check_of(*state_, *entry).scalar("a string") : default_value;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& options) {
  return choice_of(check_of(*state_, require(*state_, key)), options);
}

std::string MapReader::choice(const std::string& key, const std::string& default_value,
                              const std::vector<std::string>& options) {
  const std::optional<Entry> entry = take(*state_, key);
  return entry ? choice_of(check_of(*state_, *entry), options) : default_value;
}

// --------------------------------------------------------------------------------- sequences ---

std::vector<double> MapReader::numbers_of_length(const std::string& key, std::size_t length,
                                                 const std::vector<double>* default_value) {
  const std::optional<Entry> entry = take(*state_, key);
  if (!entry) {
    if (default_value) return *default_value;
    fail_missing(*state_, key);
  }
  const ValueCheck check = check_of(*state_, *entry);
  const std::string expected = length == 0 ? "a sequence of numbers"
                                           : "a sequence of " + std::to_string(length) + " numbers";
  if (!entry->value.IsSequence()) {
    check.fail("expected " + expected + ", got " + detail::describe(entry->value));
  }
  if (length != 0 && entry->value.size() != length) {
    check.fail("expected " + expected + ", got " + std::to_string(entry->value.size()));
  }
  std::vector<double> values;
  const SourceMark sequence_mark = state_->document->position_of(entry->value, state_->mark);
  for (const YAML::Node& element : entry->value) {
    values.push_back(ValueCheck(*state_->document, element, sequence_mark).finite_number());
  }
  return values;
}

std::vector<double> MapReader::numbers(const std::string& key) {
  return numbers_of_length(key, 0, nullptr);
}

std::vector<double> MapReader::numbers(const std::string& key,
                                       const std::vector<double>& default_value) {
  return numbers_of_length(key, 0, &default_value);
}

namespace {

std::vector<std::string> strings_of(const detail::MapState& state, const Entry& entry) {
  const ValueCheck check = check_of(state, entry);
  if (!entry.value.IsSequence()) {
    check.fail("expected a sequence of strings, got " + detail::describe(entry.value));
  }
  const SourceMark sequence_mark = state.document->position_of(entry.value, state.mark);
  std::vector<std::string> values;
  for (const YAML::Node& element : entry.value) {
    values.push_back(ValueCheck(*state.document, element, sequence_mark).scalar("a string"));
  }
  return values;
}

}  // namespace

std::vector<std::string> MapReader::strings(const std::string& key) {
  return strings_of(*state_, require(*state_, key));
}

std::vector<std::string> MapReader::strings(const std::string& key,
                                            const std::vector<std::string>& default_value) {
  const std::optional<Entry> entry = take(*state_, key);
  return entry ? strings_of(*state_, *entry) : default_value;
}

// ------------------------------------------------------------------------------------- paths ---

std::filesystem::path MapReader::path(const std::string& key, PathCheck check) {
  const Entry entry = require(*state_, key);
  const ValueCheck value = check_of(*state_, entry);
  const std::string& text = value.scalar("a file path");
  if (text.empty()) value.fail("expected a file path, got an empty string");
  const detail::OverrideOrigin* origin = state_->document->override_of(entry.value);
  const std::filesystem::path base =
      origin ? origin->path_base : state_->document->directory_of(entry.value);
  const std::filesystem::path written(text);
  const std::filesystem::path resolved =
      written.is_absolute() ? written.lexically_normal() : (base / written).lexically_normal();
  std::error_code error;
  if (check == PathCheck::must_exist && !std::filesystem::exists(resolved, error)) {
    value.fail("file not found: " + resolved.string());
  }
  return resolved;
}

// --------------------------------------------------------------------------------- structure ---

bool MapReader::has(const std::string& key) const {
  state_->known_keys.insert(key);
  return find_entry(state_->node, key).has_value();
}

MapReader MapReader::map(const std::string& key) const {
  const Entry entry = require(*state_, key);
  auto& cached = state_->children[key];
  if (!cached.empty()) return MapReader(cached.front());
  if (!entry.value.IsMap()) {
    check_of(*state_, entry)
        .fail("expected a mapping under '" + key + "', got " + detail::describe(entry.value));
  }
  const SourceMark key_mark = state_->document->position_of(entry.key, state_->mark);
  cached.push_back(make_child(*state_, entry.value, key_mark, child_name(state_->name, key)));
  return MapReader(cached.front());
}

MapReader MapReader::optional_map(const std::string& key) const {
  if (has(key)) return map(key);
  return MapReader(make_child(*state_, YAML::Node(), state_->mark, child_name(state_->name, key)));
}

std::vector<MapReader> MapReader::list_of_maps(const std::string& key) const {
  const Entry entry = require(*state_, key);
  auto& cached = state_->children[key];
  if (cached.empty()) {
    const ValueCheck check = check_of(*state_, entry);
    if (!entry.value.IsSequence()) {
      check.fail("expected a sequence of mappings, got " + detail::describe(entry.value));
    }
    const SourceMark sequence_mark = state_->document->position_of(entry.value, state_->mark);
    std::size_t index = 0;
    for (const YAML::Node& element : entry.value) {
      if (!element.IsMap()) {
        ValueCheck(*state_->document, element, sequence_mark)
            .fail("expected a mapping, got " + detail::describe(element));
      }
      const std::string name = child_name(state_->name, key) + "[" + std::to_string(index) + "]";
      cached.push_back(make_child(*state_, element, sequence_mark, name));
      ++index;
    }
  }
  std::vector<MapReader> readers;
  for (const auto& child : cached) readers.emplace_back(child);
  return readers;
}

std::vector<MapReader> MapReader::optional_list_of_maps(const std::string& key) const {
  if (!has(key)) return {};
  return list_of_maps(key);
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> names;
  if (!state_->node.IsDefined() || !state_->node.IsMap()) return names;
  for (auto it = state_->node.begin(); it != state_->node.end(); ++it) {
    names.push_back(it->first.Scalar());
    state_->known_keys.insert(names.back());
    state_->read_keys.insert(names.back());
  }
  return names;
}

void MapReader::ignore(const std::string& key) const { take(*state_, key); }

// ------------------------------------------------------------------------------------ errors ---

void MapReader::fail(const std::string& key, const std::string& message) const {
  const std::optional<Entry> entry = find_entry(state_->node, key);
  if (!entry) fail_on_map(*state_, message);
  check_of(*state_, *entry).fail(message);
}

void MapReader::fail_at_element(const std::string& key, std::size_t index,
                                const std::string& message) const {
  const std::optional<Entry> entry = find_entry(state_->node, key);
  if (!entry || !entry->value.IsSequence() || index >= entry->value.size()) fail(key, message);
  const SourceMark sequence_mark = state_->document->position_of(entry->value, state_->mark);
  state_->document->fail_at(entry->value[index], sequence_mark, message);
}

void MapReader::fail(const std::string& message) const { fail_on_map(*state_, message); }

namespace {

struct UnknownKey {
  const detail::MapState* map;
  YAML::Node key;
  SourceMark mark;
};

void collect_unknown(const detail::MapState& state, std::vector<UnknownKey>& unknown) {
  if (state.node.IsDefined() && state.node.IsMap()) {
    for (auto it = state.node.begin(); it != state.node.end(); ++it) {
      if (state.read_keys.count(it->first.Scalar()) != 0) continue;
      unknown.push_back({&state, it->first, state.document->position_of(it->first, state.mark)});
    }
  }
  for (const auto& [key, children] : state.children) {
    for (const auto& child : children) collect_unknown(*child, unknown);
  }
}

}  // namespace

void MapReader::finish() const {
  std::vector<UnknownKey> unknown;
  collect_unknown(*state_, unknown);
  if (unknown.empty()) return;
  const UnknownKey& first = *std::min_element(unknown.begin(), unknown.end(),
                                              [](const UnknownKey& a, const UnknownKey& b) {
                                                return std::make_pair(a.mark.line, a.mark.column) <
                                                       std::make_pair(b.mark.line, b.mark.column);
                                              });
  const detail::MapState& map = *first.map;
  const std::string typed = first.key.Scalar();
  // Any key the code asked for is a candidate, even one the file also gives: a mistyped
  // `--set terrain.frictoin=1` next to a written `friction` should still suggest 'friction'.
  const std::vector<std::string> candidates(map.known_keys.begin(), map.known_keys.end());
  std::string message = "unknown key '" + typed + "'";
  if (!map.name.empty()) message += " in '" + map.name + "'";
  if (const auto suggestion = closest_name(typed, candidates)) {
    message += " (did you mean '" + *suggestion + "'?)";
  } else if (!map.known_keys.empty() && map.known_keys.size() <= 12) {
    message += " (known keys: " + quoted_list({map.known_keys.begin(), map.known_keys.end()}) + ")";
  }
  map.document->fail_at(first.key, first.mark, message);
}

SourceMark MapReader::mark() const { return state_->mark; }

SourceMark MapReader::mark(const std::string& key) const {
  const std::optional<Entry> entry = find_entry(state_->node, key);
  if (!entry) return state_->mark;
  const SourceMark key_mark = state_->document->position_of(entry->key, state_->mark);
  return state_->document->position_of(entry->value, key_mark);
}

const std::string& MapReader::file() const { return state_->file; }

const std::string& MapReader::name() const { return state_->name; }

YAML::Node MapReader::node() const { return state_->node; }

}  // namespace felis::config
