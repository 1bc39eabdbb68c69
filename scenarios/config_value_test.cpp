// `felis validate --get`: values after the base chain and --set, and a scenario's model.
#include "scenarios/config_value.hpp"

#include <gtest/gtest.h>

#include "scenarios/config/config_error.hpp"
#include "scenarios/config/config_test_support.hpp"

namespace felis::scenarios {
namespace {

using config::testing::ScratchDirectory;

TEST(ConfigValue, ReadsThroughBaseFilesOverridesAndTheScenariosModel) {
  ScratchDirectory scratch;
  scratch.write("models/cat.yaml", "name: cat\ntorso: {mass: 3.30, size: [1, 2, 3]}\n");
  scratch.write("models/heavy.yaml", "base: cat.yaml\ntorso: {mass: 4.0}\n");
  const auto scenario =
      scratch.write("walk.yaml", "name: w\nmodel: models/heavy.yaml\nduration: 5\n");
  EXPECT_EQ(config_value(scenario, {}, "duration"), "5");
  EXPECT_EQ(config_value(scenario, {"duration=7"}, "duration"), "7");
  EXPECT_EQ(config_value(scenario, {}, "model"), "models/heavy.yaml");
  EXPECT_EQ(config_value(scenario, {}, "model.torso.mass"), "4.0");
  EXPECT_EQ(config_value(scenario, {"model.torso.mass=4.4"}, "model.torso.mass"), "4.4");
  EXPECT_EQ(config_value(scenario, {}, "model.torso.size"), "[1, 2, 3]");
  const std::string other = "model=" + (scratch.path() / "models/cat.yaml").string();
  EXPECT_EQ(config_value(scenario, {other}, "model.torso.mass"), "3.30");
  EXPECT_EQ(config_value(scratch.path() / "models/heavy.yaml", {}, "name"), "cat");
}

TEST(ConfigValue, AMissingKeyIsAnErrorAtTheMapThatLacksIt) {
  ScratchDirectory scratch;
  const auto model = scratch.write("cat.yaml", "name: cat\ntorso:\n  mass: 3.3\n");
  try {
    config_value(model, {}, "torso.weight");
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file, model.string());
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.column, 3);
    EXPECT_EQ(e.message, "no key 'weight' in 'torso'");
  }
  EXPECT_THROW(config_value(model, {}, "torso..mass"), config::ConfigError);
}

}  // namespace
}  // namespace felis::scenarios
