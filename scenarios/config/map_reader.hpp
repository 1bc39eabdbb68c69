// MapReader: a checked view of one YAML mapping. Typed getters report wrong types, out-of-range
// values, NaN/inf and missing keys at the offending node (file:line:col); finish() then reports
// any key the code never read, with a spelling suggestion, so a typo cannot pass silently.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/config/config_error.hpp"

namespace YAML {
class Node;
}

namespace felis::config {

namespace detail {
struct MapState;
}

/// An allowed interval for a number. Default: the whole real line (finite values only).
struct Range {
  double min = -std::numeric_limits<double>::infinity();  ///< Lower bound, default -inf (none).
  double max = std::numeric_limits<double>::infinity();   ///< Upper bound, default +inf (none).
  bool min_inclusive = true;  ///< Whether `min` itself is allowed, default true.
  bool max_inclusive = true;  ///< Whether `max` itself is allowed, default true.

  /// value > bound.
  static Range above(double bound) {
    return {bound, std::numeric_limits<double>::infinity(), false, true};
  }
  /// value >= bound.
  static Range at_least(double bound) {
    return {bound, std::numeric_limits<double>::infinity(), true, true};
  }
  /// value < bound.
  static Range below(double bound) {
    return {-std::numeric_limits<double>::infinity(), bound, true, false};
  }
  /// low <= value <= high.
  static Range closed(double low, double high) { return {low, high, true, true}; }

  /// Whether `value` lies in the interval.
  bool contains(double value) const;
  /// "duration > 0", "0 <= friction <= 2", ... (the bounds as the user reads them).
  std::string describe(const std::string& name) const;
};

/// Whether path() requires the resolved file to exist.
enum class PathCheck {
  must_exist,     ///< Input files: "file not found: ..." if absent (default).
  may_be_missing  ///< Output files and directories: only resolved.
};

class MapReader {
 public:
  // --- numbers: integers or floats; strings, booleans, NaN and +-inf are rejected -------------
  double number(const std::string& key);                         ///< Required.
  double number(const std::string& key, double default_value);   ///< Optional.
  double number_in(const std::string& key, const Range& range);  ///< Required.
  double number_in(const std::string& key, double default_value, const Range& range);

  // --- integers: decimal, fits in int ---------------------------------------------------------
  int integer(const std::string& key);
  int integer(const std::string& key, int default_value);
  int integer_in(const std::string& key, const Range& range);
  int integer_in(const std::string& key, int default_value, const Range& range);

  // --- booleans: true or false only ------------------------------------------------------------
  bool boolean(const std::string& key);
  bool boolean(const std::string& key, bool default_value);

  // --- strings: any scalar (a number is read as its text) --------------------------------------
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& default_value);

  /// One of `options` (enum-like), e.g. choice("reflex", "posture", {"posture", "none"}).
  std::string choice(const std::string& key, const std::vector<std::string>& options);
  std::string choice(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& options);

  // --- sequences ---------------------------------------------------------------------------------
  std::vector<double> numbers(const std::string& key);  ///< Any length, each finite.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& default_value);
  /// Exactly N numbers, e.g. numbers<3>("gravity").
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key);
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key, const std::array<double, N>& default_value);
  std::vector<std::string> strings(const std::string& key);
  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& default_value);

  /// A file named by this file: relative paths resolve against this file's directory (or, for a
  /// value given with --set, against the directory chosen in apply_overrides()).
  std::filesystem::path path(const std::string& key, PathCheck check = PathCheck::must_exist);

  // --- structure ---------------------------------------------------------------------------------
  /// Whether the key is present (records it as known; does not count as read).
  bool has(const std::string& key) const;
  /// A required nested mapping. Readers of the same key share state; finish() checks them too.
  MapReader map(const std::string& key) const;
  /// A nested mapping that may be absent: an absent one reads as empty (all defaults).
  MapReader optional_map(const std::string& key) const;
  /// A required sequence of mappings, e.g. `perturbations: [{t: 1, force: 5}, ...]`.
  std::vector<MapReader> list_of_maps(const std::string& key) const;
  /// Like list_of_maps(), but an absent key gives an empty list.
  std::vector<MapReader> optional_list_of_maps(const std::string& key) const;
  /// The keys in file order, for maps whose keys are names (muscle names, parameter names).
  /// Marks them all as read: the caller takes responsibility for each.
  std::vector<std::string> keys() const;
  /// Marks a key as deliberately ignored (e.g. a free-form `description`).
  void ignore(const std::string& key) const;

  // --- errors ------------------------------------------------------------------------------------
  /// Throws ConfigError at the value of `key` (or at this map if the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Throws ConfigError at element `index` of the sequence under `key`.
  [[noreturn]] void fail_at_element(const std::string& key, std::size_t index,
                                    const std::string& message) const;
  /// Throws ConfigError at this map.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws for the first (in file order) key of this map or any nested reader made from it that
  /// was never read: "unknown key 'duratoin' (did you mean 'duration'?)".
  void finish() const;

  SourceMark mark() const;                        ///< Position of this map.
  SourceMark mark(const std::string& key) const;  ///< Position of a key's value (map if absent).
  const std::string& file() const;                ///< The file this map is in.
  /// Dotted name of this map in its file ("terrain", "perturbations[2]"; "" for the top level).
  const std::string& name() const;
  /// The raw yaml-cpp node (for this layer's own code; include <yaml-cpp/yaml.h> to use it).
  YAML::Node node() const;

  /// Made by Document::root() and by the structure getters above.
  explicit MapReader(std::shared_ptr<detail::MapState> state);

 private:
  std::vector<double> numbers_of_length(const std::string& key, std::size_t length,
                                        const std::vector<double>* default_value);

  std::shared_ptr<detail::MapState> state_;
};

template <std::size_t N>
std::array<double, N> MapReader::numbers(const std::string& key) {
  const std::vector<double> values = numbers_of_length(key, N, nullptr);
  std::array<double, N> result{};
  for (std::size_t i = 0; i < N; ++i) result[i] = values[i];
  return result;
}

template <std::size_t N>
std::array<double, N> MapReader::numbers(const std::string& key,
                                         const std::array<double, N>& default_value) {
  const std::vector<double> fallback(default_value.begin(), default_value.end());
  const std::vector<double> values = numbers_of_length(key, N, &fallback);
  std::array<double, N> result{};
  for (std::size_t i = 0; i < N; ++i) result[i] = values[i];
  return result;
}

}  // namespace felis::config
