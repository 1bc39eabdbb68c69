#include "scenarios/optimize_terms_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <limits>

#include "engine/optimize/output_files.hpp"
#include "scenarios/config/config_error.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;
using sim::GaitMeasure;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The band a measure is held to when a term gives none (nullopt: the term must give one).
struct MeasureDefaults {
  bool has_band;
  double lower, upper;
  double weight;
};

MeasureDefaults defaults_of(GaitMeasure measure) {
  switch (measure) {
    case GaitMeasure::survival:
      return {true, 0.0, 0.0, 100.0};
    case GaitMeasure::steady_speed:
      return {false, 0.0, 0.0, 200.0};
    case GaitMeasure::phase_error:
      return {true, 0.0, 0.0, 20.0};
    case GaitMeasure::duty_factor:
      return {false, 0.0, 0.0, 10.0};
    case GaitMeasure::stride_length:
      return {true, 0.2, kInf, 100.0};
    case GaitMeasure::cycle:
      return {false, 0.0, 0.0, 10.0};
    case GaitMeasure::foot_clearance:
      return {true, 0.015, kInf, 100.0};
    case GaitMeasure::cost_of_transport:
      return {true, 0.0, 0.0, 1.0};
    case GaitMeasure::speed_fluctuation:
      return {true, 0.0, 0.0, 10.0};
    case GaitMeasure::pitch_fluctuation:
      return {true, 0.0, 0.0, 10.0};
    case GaitMeasure::forward_fraction:
      return {true, 0.95, 1.0, 10.0};
    case GaitMeasure::short_liftoffs:
      return {true, 0.0, 0.0, 1.0};
    case GaitMeasure::swing_duration:
      return {false, 0.0, 0.0, 100.0};
    case GaitMeasure::speed_order:
      return {true, -kInf, 0.0, 200.0};
  }
  return {false, 0.0, 0.0, 1.0};
}

std::vector<std::string> measure_words() {
  std::vector<std::string> words;
  for (GaitMeasure m : sim::all_gait_measures()) words.push_back(sim::gait_measure_name(m));
  return words;
}

std::size_t scenario_index(const MapReader& term, const std::string& key, const std::string& name,
                           const std::vector<std::string>& names) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    term.fail(key, "no scenario named '" + name + "' in `scenarios` (" + known + ")");
  }
  return static_cast<std::size_t>(it - names.begin());
}

// The band of a term: `band: [lo, hi]`, or `at_least: lo` / `at_most: hi`, or the measure's own.
void read_band(MapReader& m, GaitMeasure measure, sim::GaitTerm& term) {
  const MeasureDefaults d = defaults_of(measure);
  const int given = static_cast<int>(m.has("band")) + static_cast<int>(m.has("at_least")) +
                    static_cast<int>(m.has("at_most"));
  if (measure == GaitMeasure::speed_order) {
    if (given > 0) m.fail("speed_order takes `factor`, not a band");
    term.lower = d.lower;
    term.upper = d.upper;
    return;
  }
  if (m.has("band") && given > 1) m.fail("band", "give `band` or `at_least`/`at_most`, not both");
  if (m.has("band")) {
    const auto band = m.numbers<2>("band");
    if (!(band[0] <= band[1])) {
      m.fail("band", "inverted band [" + optimize::format_number(band[0]) + ", " +
                         optimize::format_number(band[1]) +
                         "]: expected [lower, upper] with "
                         "lower <= upper");
    }
    term.lower = band[0];
    term.upper = band[1];
  } else if (given > 0) {
    term.lower = m.number("at_least", -kInf);
    term.upper = m.number("at_most", kInf);
    if (!(term.lower <= term.upper)) m.fail("at_most", "at_most is below at_least");
  } else if (d.has_band) {
    term.lower = d.lower;
    term.upper = d.upper;
  } else {
    m.fail("measure", std::string("measure ") + sim::gait_measure_name(measure) +
                          " needs a target: `band: [lower, upper]`, `at_least` or `at_most`");
  }
}

std::string default_label(const sim::GaitTerm& term, const std::vector<std::string>& names) {
  std::string label = sim::gait_measure_name(term.measure);
  if (term.measure == GaitMeasure::speed_order)
    return label + "[" + names[term.faster] + ">" + names[term.slower] + "]";
  if (!term.scenarios.empty()) {
    label += "[";
    for (std::size_t i = 0; i < term.scenarios.size(); ++i)
      label += (i ? "," : "") + names[term.scenarios[i]];
    label += "]";
  }
  return label;
}

}  // namespace

std::vector<sim::GaitTerm> read_gait_terms(const MapReader& root,
                                           const std::vector<std::string>& scenario_names) {
  std::vector<sim::GaitTerm> terms;
  std::vector<MapReader> entries = root.list_of_maps("terms");
  if (entries.empty()) root.fail("terms", "expected at least one term");
  const std::vector<std::string> words = measure_words();
  for (MapReader& m : entries) {
    sim::GaitTerm term;
    const std::string word = m.choice("measure", words);
    term.measure = sim::all_gait_measures()[static_cast<std::size_t>(
        std::find(words.begin(), words.end(), word) - words.begin())];
    const MeasureDefaults d = defaults_of(term.measure);
    if (term.measure == GaitMeasure::speed_order) {
      term.faster = scenario_index(m, "faster", m.string("faster"), scenario_names);
      term.slower = scenario_index(m, "slower", m.string("slower"), scenario_names);
      term.factor = m.number_in("factor", 1.0, Range::above(0.0));
      if (m.has("scenarios")) m.fail("scenarios", "speed_order names `faster` and `slower`");
    } else {
      const std::vector<std::string> names = m.strings("scenarios", {});
      for (std::size_t i = 0; i < names.size(); ++i) {
        const auto it = std::find(scenario_names.begin(), scenario_names.end(), names[i]);
        if (it == scenario_names.end())
          m.fail_at_element("scenarios", i, "no scenario named '" + names[i] + "' in `scenarios`");
        term.scenarios.push_back(static_cast<std::size_t>(it - scenario_names.begin()));
      }
    }
    read_band(m, term.measure, term);
    term.tolerance = m.number_in("tolerance", 0.0, Range::at_least(0.0));
    if (m.has("weight") && m.number("weight") < 0.0)
      m.fail("weight",
             "expected a weight >= 0, got " + optimize::format_number(m.number("weight")));
    term.weight = m.number_in("weight", d.weight, Range::at_least(0.0));
    term.constraint = m.choice("role", "objective", {"objective", "constraint"}) == "constraint";
    term.label = m.string("label", default_label(term, scenario_names));
    terms.push_back(std::move(term));
  }
  for (std::size_t i = 0; i < terms.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (terms[i].label == terms[j].label) {
        entries[i].fail("two terms are both labelled '" + terms[i].label + "': give one a `label`");
      }
    }
  }
  return terms;
}

std::vector<std::vector<std::string>> read_variants(const MapReader& root) {
  std::vector<std::vector<std::string>> variants;
  for (const MapReader& m : root.optional_list_of_maps("variants")) {
    std::vector<std::string> overrides;
    const YAML::Node node = m.node();
    for (const std::string& key : m.keys()) {
      const YAML::Node value = node[key];
      if (!value.IsScalar()) m.fail(key, "expected a scalar value (as with --set)");
      overrides.push_back(key + "=" + value.Scalar());
    }
    variants.push_back(std::move(overrides));
  }
  if (variants.empty()) variants.emplace_back();
  return variants;
}

namespace {

// The number written at a dotted key of a YAML file or of its base files, if any.
std::optional<double> value_in_file(const std::filesystem::path& file, const std::string& key) {
  // Through Document::load, so that a value a `base:` file writes counts: a stage's scenario file
  // that only changes the period must start the other free keys at its base's values.
  YAML::Node node = config::Document::load(file).root().node();
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key.find('.', begin);
    const std::string part = key.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (!node.IsMap() || !node[part]) return std::nullopt;
    node = node[part];
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  if (!node.IsScalar()) return std::nullopt;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::vector<FreeScenarioKey> read_free_keys(const MapReader& root,
                                            const std::vector<std::string>& scenario_names,
                                            const std::vector<std::filesystem::path>& files) {
  std::vector<FreeScenarioKey> keys;
  MapReader free = root.optional_map("free");
  for (const std::string& name : free.keys()) {
    FreeScenarioKey key;
    key.name = name;
    const std::size_t dot = name.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
      free.fail(name, "expected <scenario name>.<dotted key>, e.g. walk.controller.cpg.period");
    const std::string scenario = name.substr(0, dot);
    key.key = name.substr(dot + 1);
    const auto it = std::find(scenario_names.begin(), scenario_names.end(), scenario);
    if (it == scenario_names.end())
      free.fail(name, "no scenario named '" + scenario + "' in `scenarios`");
    key.scenario = static_cast<std::size_t>(it - scenario_names.begin());
    const auto range = free.numbers<2>(name);
    if (!(range[0] < range[1])) {
      free.fail(name, "expected a range [lower, upper] with lower < upper, got [" +
                          optimize::format_number(range[0]) + ", " +
                          optimize::format_number(range[1]) + "]");
    }
    key.lower = range[0];
    key.upper = range[1];
    for (double value : range) {
      try {
        load_scenario(files[key.scenario], {key.key + "=" + optimize::format_number(value)});
      } catch (const config::ConfigError& e) {
        free.fail(name, "free key '" + name + "' does not apply to " +
                            files[key.scenario].string() + ": " + e.what());
      }
    }
    key.start = value_in_file(files[key.scenario], key.key).value_or(0.5 * (key.lower + key.upper));
    if (!(key.start >= key.lower && key.start <= key.upper)) {
      free.fail(name, "the scenario's value " + optimize::format_number(key.start) +
                          " lies outside the range");
    }
    keys.push_back(std::move(key));
  }
  return keys;
}

}  // namespace felis::scenarios
