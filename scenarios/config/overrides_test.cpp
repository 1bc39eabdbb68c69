#include "scenarios/config/overrides.hpp"

#include <gtest/gtest.h>

#include "scenarios/config/config_test_support.hpp"

namespace felis::config {
namespace {

using testing::expect_config_error;

// Line 1 "duration: 5" (value at column 11); line 2 "terrain:"; line 3 "  friction: 0.6"
// (the terrain map starts at column 3, the value at column 13); line 4 "gravity: [0, 0, -9.81]".
const char* const kScenario =
    "duration: 5\n"
    "terrain:\n"
    "  friction: 0.6\n"
    "gravity: [0, 0, -9.81]\n";

Document scenario_with(const std::vector<std::string>& overrides) {
  Document document = Document::parse(kScenario, "walk.yaml");
  apply_overrides(document, overrides);
  return document;
}

TEST(ApplyOverrides, SetsANestedKey) {
  const Document document = scenario_with({"terrain.friction=0.9"});
  MapReader root = document.root();
  EXPECT_EQ(root.map("terrain").number("friction"), 0.9);
  EXPECT_EQ(root.number("duration"), 5.0);
  root.numbers<3>("gravity");
  EXPECT_NO_THROW(root.finish());
}

TEST(ApplyOverrides, LaterOverrideWins) {
  const Document document = scenario_with({"duration=1", "duration=20"});
  EXPECT_EQ(document.root().number("duration"), 20.0);
}

TEST(ApplyOverrides, BadValueTypeIsReportedAtTheReplacedValueAndNamesTheOverride) {
  const Document document = scenario_with({"duration=abc"});
  const ConfigError error = expect_config_error([&] { document.root().number("duration"); });
  EXPECT_EQ(std::string(error.what()),
            "walk.yaml:1:11: error: expected a number, got 'abc' (from --set duration=abc)");
}

TEST(ApplyOverrides, OverriddenValuesAreRangeChecked) {
  const Document document = scenario_with({"duration=1", "duration=-1"});
  const ConfigError error =
      expect_config_error([&] { document.root().number_in("duration", Range::above(0.0)); });
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 11);
  EXPECT_EQ(error.message, "expected duration > 0, got -1 (from --set duration=-1)");
}

TEST(ApplyOverrides, UnknownIntermediateKeyIsAnError) {
  Document document = Document::parse(kScenario, "walk.yaml");
  const ConfigError error =
      expect_config_error([&] { apply_overrides(document, {"terrian.friction=0.6"}); });
  EXPECT_EQ(error.file, "walk.yaml");
  EXPECT_EQ(error.line, 1);  // the top-level map, which lacks 'terrian'
  EXPECT_EQ(error.column, 1);
  EXPECT_EQ(error.message,
            "--set terrian.friction=0.6: no key 'terrian' in the top level "
            "(did you mean 'terrain'?)");
}

TEST(ApplyOverrides, NewKeyInAnExistingMapIsValidatedLikeAnyKey) {
  const Document document = scenario_with({"terrain.kind=hill", "terrain.frictoin=1"});
  MapReader root = document.root();
  root.number("duration");
  root.numbers("gravity");
  MapReader terrain = root.map("terrain");
  EXPECT_EQ(terrain.string("kind", "flat"), "hill");
  terrain.number("friction");
  const ConfigError error = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(error.line, 3);  // the terrain map the key was added to
  EXPECT_EQ(error.column, 3);
  EXPECT_EQ(error.message,
            "unknown key 'frictoin' in 'terrain' (did you mean 'friction'?) "
            "(from --set terrain.frictoin=1)");
}

TEST(ApplyOverrides, AddressingInsideAScalarIsAnError) {
  Document document = Document::parse(kScenario, "walk.yaml");
  const ConfigError error =
      expect_config_error([&] { apply_overrides(document, {"duration.x=1"}); });
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 11);
  EXPECT_EQ(error.message, "--set duration.x=1: 'duration' is not a mapping, it holds '5'");
}

TEST(ApplyOverrides, SequenceElementsAreAddressedByIndex) {
  const Document document = scenario_with({"gravity.2=-1.62"});
  EXPECT_EQ(document.root().numbers<3>("gravity")[2], -1.62);
  Document out_of_range = Document::parse(kScenario, "walk.yaml");
  const ConfigError error =
      expect_config_error([&] { apply_overrides(out_of_range, {"gravity.3=1"}); });
  EXPECT_EQ(error.line, 4);
  EXPECT_EQ(error.column, 10);  // the '[' after "gravity: "
}

TEST(ApplyOverrides, AFlowSequenceReplacesAWholeValue) {
  const Document document = scenario_with({"gravity=[0, 0, -3]"});
  EXPECT_EQ(document.root().numbers<3>("gravity")[2], -3.0);
}

TEST(ApplyOverrides, MalformedArgumentsNameTheCommandLine) {
  Document document = Document::parse(kScenario, "walk.yaml");
  const ConfigError no_equals =
      expect_config_error([&] { apply_overrides(document, {"duration"}); });
  EXPECT_EQ(std::string(no_equals.what()),
            "<command line>:1:1: error: --set duration: expected key=value");
  // "a..b=1": the empty segment starts at column 3.
  EXPECT_EQ(expect_config_error([&] { apply_overrides(document, {"a..b=1"}); }).column, 3);
  // "gains=[1, 2": '=' is column 6, the unclosed '[' column 7.
  const ConfigError syntax =
      expect_config_error([&] { apply_overrides(document, {"gains=[1, 2"}); });
  EXPECT_EQ(syntax.file, "<command line>");
  EXPECT_EQ(syntax.column, 7);
}

TEST(ApplyOverrides, RelativePathsFromTheCommandLineResolveAgainstTheChosenBase) {
  Document from_shell = Document::parse("params: paper.yaml\n", "/tmp/cfg/walk.yaml");
  apply_overrides(from_shell, {"params=other.yaml"});
  EXPECT_EQ(from_shell.root().path("params", PathCheck::may_be_missing),
            (std::filesystem::current_path() / "other.yaml").lexically_normal());
  Document from_file = Document::parse("params: paper.yaml\n", "/tmp/cfg/walk.yaml");
  apply_overrides(from_file, {"params=other.yaml"}, OverridePathBase::document_directory);
  EXPECT_EQ(from_file.root().path("params", PathCheck::may_be_missing),
            std::filesystem::path("/tmp/cfg/other.yaml"));
}

TEST(ApplyOverrides, EmptyDocumentAcceptsTopLevelKeys) {
  Document document = Document::parse("", "walk.yaml");
  apply_overrides(document, {"duration=7"});
  EXPECT_EQ(document.root().number("duration"), 7.0);
}

}  // namespace
}  // namespace felis::config
