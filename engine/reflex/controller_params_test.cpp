#include "engine/reflex/controller_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace felis::reflex {
namespace {

TEST(ParameterTable, NamesAreUniqueAsciiIdentifiers) {
  ControllerParams p;
  std::set<std::string> names;
  const std::regex identifier("[A-Za-z][A-Za-z0-9_]*");
  for (const auto& entry : controller_parameter_table(p)) {
    EXPECT_TRUE(std::regex_match(entry.name, identifier)) << entry.name;
    EXPECT_TRUE(names.insert(entry.name).second) << "duplicate " << entry.name;
    EXPECT_FALSE(entry.doc.empty()) << entry.name;
  }
}

TEST(ParameterTable, CoversEveryDoubleFieldExactlyOnce) {
  // All doubles of ControllerParams precede `options`, so their count is offsetof(options) / 8.
  ControllerParams p;
  const auto table = controller_parameter_table(p);
  const std::size_t double_fields = offsetof(ControllerParams, options) / sizeof(double);
  EXPECT_EQ(table.size(), double_fields);
  std::set<const double*> pointers;
  const auto* begin = reinterpret_cast<const double*>(&p);
  for (const auto& entry : table) {
    EXPECT_TRUE(pointers.insert(entry.value).second) << "two names for one field: " << entry.name;
    EXPECT_GE(entry.value, begin) << entry.name;
    EXPECT_LT(entry.value, begin + double_fields) << entry.name;
  }
}

TEST(ParameterTable, WritesThroughToTheStruct) {
  ControllerParams p;
  for (auto& entry : controller_parameter_table(p)) {
    if (entry.name == "G_BFA_LS") *entry.value = 321.0;
  }
  EXPECT_DOUBLE_EQ(p.G_BFA_LS, 321.0);
}

TEST(OptionTable, NamesUniqueAndChoicesRoundTrip) {
  ControllerParams p;
  std::set<std::string> names;
  for (auto& option : controller_option_table(p)) {
    EXPECT_TRUE(names.insert(option.name).second) << option.name;
    ASSERT_GE(option.choices.size(), 2u) << option.name;
    // The default is the first listed choice.
    EXPECT_EQ(option.get(), option.choices.front()) << option.name;
    for (const auto& choice : option.choices) {
      EXPECT_TRUE(option.set(choice));
      EXPECT_EQ(option.get(), choice);
    }
    const std::string before = option.get();
    EXPECT_FALSE(option.set("no_such_choice"));
    EXPECT_EQ(option.get(), before);
  }
  EXPECT_EQ(names.size(), 24u);
}

TEST(OptionTable, SetChangesTheEnumField) {
  ControllerParams p;
  for (auto& option : controller_option_table(p)) {
    if (option.name == "stretch_force_combination") {
      EXPECT_TRUE(option.set("sum"));
    }
    if (option.name == "pf_elbow") {
      EXPECT_TRUE(option.set("Y1"));
    }
  }
  EXPECT_EQ(p.options.stretch_force_combination, StretchForceCombination::sum);
  EXPECT_EQ(p.options.pf_elbow, PfSource::Y1);
}

TEST(SharedRows, TiedCopiesPrimaryIntoSecondary) {
  ControllerParams p;
  p.G_BFA_LS = 300.0;
  p.G_IP_LS = 1.0;
  p.G_WF_Y = 0.5;
  p.G_WE_Y = 0.0;
  const ControllerParams tied = resolve_shared_rows(p);
  EXPECT_DOUBLE_EQ(tied.G_IP_LS, 300.0);
  EXPECT_DOUBLE_EQ(tied.G_WE_Y, 0.5);
  EXPECT_EQ(shared_table_rows().size(), 9u);
  p.options.shared_table_rows = SharedTableRows::independent;
  const ControllerParams independent = resolve_shared_rows(p);
  EXPECT_DOUBLE_EQ(independent.G_IP_LS, 1.0);
  EXPECT_DOUBLE_EQ(independent.G_WE_Y, 0.0);
}

TEST(Validate, RejectsUnusableValues) {
  ControllerParams p;
  EXPECT_NO_THROW(validate(p));
  p.stance_F_off = p.stance_F_on;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = ControllerParams{};
  p.force_delay = -0.01;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = ControllerParams{};
  p.G_VA_Y = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = ControllerParams{};
  p.swing_onset_delay = -0.1;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = ControllerParams{};
  p.G_stance_V = -1.0;  // a negative velocity gain would make the reflex an accelerator
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// configs/params/paper.yaml must list every parameter and option, and its values must be the
// struct's defaults (which are the paper's Table I values): one source of truth, checked.
// Read with a line regex, not a YAML parser: the engine does not link yaml-cpp.
std::string read_paper_yaml() {
  std::ifstream file(std::string(FELIS_SOURCE_DIR) + "/configs/params/paper.yaml");
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(PaperYaml, ListsEveryParameterWithTheDefaultValue) {
  const std::string yaml = read_paper_yaml();
  ASSERT_FALSE(yaml.empty());
  std::map<std::string, double> values;
  std::map<std::string, int> free;
  const std::regex entry(R"(\n  ([A-Za-z0-9_]+): \{value: ([-+0-9.eE]+)(, range: \[([^\]]*)\])?)");
  for (auto it = std::sregex_iterator(yaml.begin(), yaml.end(), entry);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    EXPECT_EQ(values.count(name), 0u) << "listed twice: " << name;
    values[name] = std::stod((*it)[2]);
    free[name] = (*it)[3].matched ? 1 : 0;
  }
  ControllerParams p;
  const auto table = controller_parameter_table(p);
  EXPECT_EQ(values.size(), table.size());
  int free_count = 0;
  for (const auto& e : table) {
    ASSERT_EQ(values.count(e.name), 1u) << "missing in paper.yaml: " << e.name;
    EXPECT_DOUBLE_EQ(values[e.name], *e.value) << e.name;
    free_count += free[e.name];
  }
  // The paper optimises 32 parameters: 8 pattern-formation + 24 reflex.
  EXPECT_EQ(free_count, 32);
  // Secondary symbols of shared rows are fixed (they copy their primary).
  for (const auto& row : shared_table_rows()) {
    EXPECT_EQ(free[row.secondary], 0) << row.secondary;
    EXPECT_EQ(free[row.primary], 1) << row.primary;
  }
}

TEST(PaperYaml, ListsEveryOptionWithTheDefaultChoice) {
  const std::string yaml = read_paper_yaml();
  const std::size_t options_at = yaml.find("\noptions:");
  ASSERT_NE(options_at, std::string::npos);
  const std::string section = yaml.substr(options_at);
  ControllerParams p;
  for (auto& option : controller_option_table(p)) {
    const std::regex line("\\n  " + option.name + ": ([A-Za-z0-9_]+)");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(section, match, line)) << "missing option " << option.name;
    EXPECT_EQ(match[1].str(), option.get()) << option.name;
  }
}

}  // namespace
}  // namespace felis::reflex
