#include "scenarios/parameter_file.hpp"

#include <charconv>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "engine/common/number_text.hpp"
#include "scenarios/config/closest_name.hpp"
#include "scenarios/config/document.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;

// A value written into a parameter file or a message: the shortest text that reads back to the
// same double, so that a file the optimiser writes runs exactly the candidate it evaluated (the
// gaits are chaotic: one part in 1e14 changes a 5 s distance by percents).
std::string num(double v) { return number_text(v); }

// "unknown parameter 'G_BFA_LL' (did you mean 'G_BFA_L'?)" at that key.
[[noreturn]] void fail_unknown(const MapReader& map, const std::string& what,
                               const std::string& name, const std::vector<std::string>& known) {
  const auto suggestion = config::closest_name(name, known);
  map.fail(name, "unknown " + what + " '" + name + "'" +
                     (suggestion ? " (did you mean '" + *suggestion + "'?)" : ""));
}

// Under shared_table_rows: independent both symbols of a two-symbol Table I row are parameters,
// and the second one must carry a range of its own (a file that frees only the first would
// otherwise search half the row and leave the other half at a value nobody chose). A row whose
// two symbols are both listed without a range is fixed as a whole (a set an earlier search found,
// held still while a later one moves other values) and loads. The error stands at the second
// symbol's entry, or at the option when the file does not list it.
void check_independent_rows(const MapReader& parameters, const MapReader& options,
                            const std::vector<ParameterEntry>& entries) {
  auto entry_named = [&entries](const char* name) -> const ParameterEntry* {
    for (const ParameterEntry& e : entries)
      if (e.name == name) return &e;
    return nullptr;
  };
  for (const reflex::SharedRow& row : reflex::shared_table_rows()) {
    const ParameterEntry* secondary = entry_named(row.secondary);
    const ParameterEntry* primary = entry_named(row.primary);
    if (secondary != nullptr && secondary->free) continue;
    if (secondary != nullptr && primary != nullptr && !primary->free) continue;  // fixed row
    std::string why = "with shared_table_rows: independent, the second symbol of Table I's row " +
                      std::string(row.primary) + ", " + row.secondary +
                      " is a parameter of its own and needs a range";
    if (primary != nullptr && primary->free)
      why += " (the row's: " + std::string(row.primary) + " has [" + num(primary->lower) + ", " +
             num(primary->upper) + "])";
    if (secondary != nullptr)
      parameters.fail(row.secondary, std::string(row.secondary) + ": " + why);
    options.fail("shared_table_rows", std::string(row.secondary) + " is not listed: " + why);
  }
}

}  // namespace

std::vector<ParameterEntry> ParameterFile::free_parameters() const {
  std::vector<ParameterEntry> out;
  for (const ParameterEntry& e : entries)
    if (e.free) out.push_back(e);
  return out;
}

ParameterFile load_parameter_file(const std::filesystem::path& file) {
  config::Document doc = config::Document::load(file);
  MapReader root = doc.root();
  ParameterFile out;
  out.file = file;
  std::vector<reflex::NamedParameter> table = reflex::controller_parameter_table(out.params);
  std::map<std::string, double*> by_name;
  std::vector<std::string> known;
  for (const auto& p : table) {
    by_name[p.name] = p.value;
    known.push_back(p.name);
  }
  MapReader parameters = root.map("parameters");
  for (const std::string& name : parameters.keys()) {
    auto it = by_name.find(name);
    if (it == by_name.end()) fail_unknown(parameters, "parameter", name, known);
    MapReader entry = parameters.map(name);
    ParameterEntry e;
    e.name = name;
    e.value = entry.number("value");
    if (entry.has("range")) {
      const std::array<double, 2> range = entry.numbers<2>("range");
      if (!(range[0] < range[1])) entry.fail("range", "expected [lower, upper] with lower < upper");
      if (e.value < range[0] || e.value > range[1])
        entry.fail("value", "expected the value inside its range [" + num(range[0]) + ", " +
                                num(range[1]) + "], got " + num(e.value));
      e.free = true;
      e.lower = range[0];
      e.upper = range[1];
    }
    if (entry.has("paper")) e.paper = entry.number("paper");
    *it->second = e.value;
    out.entries.push_back(e);
  }
  MapReader options = root.optional_map("options");
  std::vector<reflex::NamedOption> option_table = reflex::controller_option_table(out.params);
  std::vector<std::string> option_names;
  for (const auto& o : option_table) option_names.push_back(o.name);
  for (const std::string& name : options.keys()) {
    const reflex::NamedOption* option = nullptr;
    for (const auto& o : option_table)
      if (o.name == name) option = &o;
    if (option == nullptr) fail_unknown(options, "option", name, option_names);
    const std::string choice = options.string(name);
    if (!option->set(choice)) {
      std::string list;
      for (const auto& c : option->choices) list += (list.empty() ? "" : ", ") + c;
      options.fail(name, "expected one of " + list + ", got '" + choice + "'");
    }
    out.options.emplace_back(name, choice);
  }
  if (out.params.options.shared_table_rows == reflex::SharedTableRows::independent)
    check_independent_rows(parameters, options, out.entries);
  root.finish();
  try {
    reflex::validate(reflex::resolve_shared_rows(out.params));
  } catch (const std::invalid_argument& e) {
    root.fail(std::string("parameters do not work together: ") + e.what());
  }
  return out;
}

void set_parameters(reflex::ControllerParams& params, const std::vector<std::string>& names,
                    const std::vector<double>& values) {
  if (names.size() != values.size()) throw std::invalid_argument("names and values differ in size");
  std::vector<reflex::NamedParameter> table = reflex::controller_parameter_table(params);
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool found = false;
    for (auto& p : table)
      if (p.name == names[i]) {
        *p.value = values[i];
        found = true;
        break;
      }
    if (!found) throw std::invalid_argument("unknown controller parameter '" + names[i] + "'");
  }
}

std::string format_parameter_file(const ParameterFile& base, const std::vector<double>& free_values,
                                  const std::string& header) {
  std::string y;
  std::size_t line_start = 0;
  while (line_start < header.size()) {
    std::size_t end = header.find('\n', line_start);
    if (end == std::string::npos) end = header.size();
    y += "# " + header.substr(line_start, end - line_start) + "\n";
    line_start = end + 1;
  }
  y += "parameters:\n";
  std::size_t next_free = 0;
  for (const ParameterEntry& e : base.entries) {
    double value = e.value;
    if (e.free) {
      if (next_free >= free_values.size())
        throw std::invalid_argument("fewer free values than free parameters");
      value = free_values[next_free++];
    }
    y += "  " + e.name + ": {value: " + num(value);
    if (e.free) y += ", range: [" + num(e.lower) + ", " + num(e.upper) + "]";
    if (e.paper) y += ", paper: " + num(*e.paper);
    y += "}\n";
  }
  if (next_free != free_values.size())
    throw std::invalid_argument("more free values than free parameters");
  if (!base.options.empty()) {
    y += "options:\n";
    for (const auto& [name, choice] : base.options) y += "  " + name + ": " + choice + "\n";
  }
  return y;
}

}  // namespace felis::scenarios
