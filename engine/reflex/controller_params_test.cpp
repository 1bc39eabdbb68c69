#include "engine/reflex/controller_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <regex>
#include <set>
#include <stdexcept>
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
  EXPECT_EQ(names.size(), 31u);  // 17 readings of the paper + 14 options of ours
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

// Table I of the paper, typed from the paper (value, printed range), in the names of our reading
// (docs/model.md, Table I resolution): 8 pattern-formation rows and 22 reflex rows.
struct TableIRow {
  const char* name;
  double value, lower, upper;
};
const TableIRow kTableI[] = {
    {"phi_1_H", 0.034, -2, 10},
    {"phi_2_H", 0.230, -2, 10},
    {"phi_1_F", 3.934, -2, 10},
    {"phi_2_F", 0.0143, -2, 10},
    {"psi_1_H", 13.234, 5, 45},
    {"psi_2_H", 29.756, 5, 45},
    {"psi_1_F", 1.320, 5, 45},
    {"psi_2_F", 32.120, 5, 45},
    {"G_BFA_F", 3.455, 0.5, 3.5},
    {"G_BFA_L", 1080, 300, 1100},
    {"l_off_BFA", 0.000247, 0.0002, 0.0006},
    {"G_BFP_F", 3.51, 3.5, 8.5},
    {"C_BFP_s", 0.9846, 0.65, 1.35},
    {"G_BFA_LS", 238.2, 200, 400},
    {"G_VA_Y", 0.836, 0.1, 1.0},
    {"C_VA", 0.161, 0.1, 1.0},
    {"G_BFP_Y", 0.242, 0.1, 1.0},
    {"C_BFP", 0.199, 0.0, 0.2},
    {"G_BFP_FS", 0.379, 0.1, 1.0},
    {"G_SF_F", 6.952, 3, 7},
    {"G_SF_L", 50.2, 50, 150},
    {"l_off_SF", 0.000073, -0.0001, 0.0003},
    {"G_SF_FA", 2.02, 1, 5},
    {"G_SE_F", 255.199, 100, 300},
    {"C_EE", 0.73, 0.4, 0.8},
    {"C_WF", 0.2058, 0.2, 0.4},
    {"G_SF_Y", 0.009, 0, 1},
    {"G_EF_Y", 0.017, 0, 1},
    {"G_EF_L", 543.8, 200, 800},
    {"G_WF_Y", 0.095, 0, 1},
};

const ParameterSpec& spec_named(const std::string& name) {
  for (const ParameterSpec& spec : controller_parameter_specs())
    if (spec.name == name) return spec;
  throw std::out_of_range("no parameter " + name);
}

TEST(ParameterList, DefaultsAndRangesAreTableIAsPrinted) {
  ASSERT_EQ(std::size(kTableI), 30u);  // Table I's rows
  std::set<std::string> printed;
  for (const TableIRow& row : kTableI) {
    const ParameterSpec& spec = spec_named(row.name);
    EXPECT_EQ(spec.value, row.value) << row.name;
    EXPECT_TRUE(spec.printed) << row.name;
    EXPECT_TRUE(spec.free) << row.name;
    EXPECT_EQ(spec.origin, Origin::paper) << row.name;
    if (std::string(row.name) == "psi_1_F") {
      // 1.32 lies below the printed 5..45: the range is widened down to 1, not the value moved.
      EXPECT_EQ(spec.lower, 1.0);
      EXPECT_EQ(spec.upper, row.upper);
    } else {
      EXPECT_EQ(spec.lower, row.lower) << row.name;
      EXPECT_EQ(spec.upper, row.upper) << row.name;
    }
    printed.insert(row.name);
  }
  // No other entry claims a printed value.
  for (const ParameterSpec& spec : controller_parameter_specs())
    EXPECT_EQ(spec.printed, printed.count(spec.name) == 1) << spec.name;
}

TEST(ParameterList, ThePaperOptimisesThirtyTwoParameters) {
  // "There are 32 parameters to be optimized": Table I's 30 rows and G_BFA^y, G_IP^y (no row).
  std::set<std::string> free;
  for (const ParameterSpec& spec : controller_parameter_specs()) {
    if (!spec.free) continue;
    free.insert(spec.name);
    EXPECT_LT(spec.lower, spec.upper) << spec.name;
    EXPECT_GE(spec.value, spec.lower) << spec.name;
    EXPECT_LE(spec.value, spec.upper) << spec.name;
  }
  EXPECT_EQ(free.size(), 32u);
  EXPECT_EQ(free.count("G_BFA_Y"), 1u);
  EXPECT_EQ(free.count("G_IP_Y"), 1u);
  // The second symbol of a two-symbol row is fixed and starts equal to the first.
  for (const SharedRow& row : shared_table_rows()) {
    EXPECT_EQ(free.count(row.secondary), 0u) << row.secondary;
    EXPECT_EQ(free.count(row.primary), 1u) << row.primary;
    EXPECT_EQ(spec_named(row.secondary).value, spec_named(row.primary).value) << row.secondary;
  }
}

TEST(ParameterList, OurAdditionsAreFixedAndTheFeedbackOfThemOff) {
  // paper.yaml runs the laws as printed: none of our parameters is free, and every gain of our
  // extra feedback terms (G_*) and every set-point shift (lambda_*) defaults to 0.
  int ours = 0;
  for (const ParameterSpec& spec : controller_parameter_specs()) {
    if (spec.origin != Origin::ours) continue;
    ++ours;
    EXPECT_FALSE(spec.free) << spec.name;
    const std::string name = spec.name;
    if (name.rfind("G_", 0) == 0 || name.rfind("lambda", 0) == 0) {
      EXPECT_EQ(spec.value, 0.0) << name;
    }
  }
  EXPECT_GT(ours, 0);
  EXPECT_EQ(spec_named("S0_IP").origin, Origin::ours);
  EXPECT_EQ(spec_named("G_BFA_LS").origin, Origin::paper);
}

TEST(ParameterList, ValueTextsReadBackToTheDefaults) {
  // paper.yaml writes the list's own digits (Table I's "0.230"): they must be the same doubles.
  for (const ParameterSpec& spec : controller_parameter_specs()) {
    EXPECT_EQ(std::stod(spec.value_text), spec.value) << spec.name;
    if (!spec.free) continue;
    EXPECT_EQ(std::stod(spec.lower_text), spec.lower) << spec.name;
    EXPECT_EQ(std::stod(spec.upper_text), spec.upper) << spec.name;
  }
}

TEST(ParameterList, FieldDefaultsAreTheListsValues) {
  const ControllerParams p;
  for (const ParameterSpec& spec : controller_parameter_specs())
    EXPECT_EQ(p.*spec.field, spec.value) << spec.name;
}

}  // namespace
}  // namespace felis::reflex
