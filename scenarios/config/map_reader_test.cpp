#include "scenarios/config/map_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/config/config_test_support.hpp"
#include "scenarios/config/document.hpp"

namespace felis::config {
namespace {

using testing::expect_config_error;
using testing::ScratchDirectory;

// Columns below are counted by hand from the YAML text: in "duration: x" the value starts at
// column 11 (8 letters, ':', space).

ConfigError number_error(const std::string& text, const Range& range = Range{}) {
  const Document document = Document::parse(text, "s.yaml");
  return expect_config_error([&] { document.root().number_in("duration", range); });
}

TEST(MapReader, UnknownKeyIsReportedWithASuggestion) {
  const Document document = Document::parse("name: walk\nduratoin: 5\n", "s.yaml");
  MapReader root = document.root();
  EXPECT_EQ(root.string("name"), "walk");
  EXPECT_EQ(root.number("duration", 10.0), 10.0);  // absent: the default
  const ConfigError error = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(std::string(error.what()),
            "s.yaml:2:1: error: unknown key 'duratoin' (did you mean 'duration'?)");
}

TEST(MapReader, UnknownKeyInANestedMapNamesTheMap) {
  const Document document = Document::parse("terrain:\n  frictoin: 0.6\n", "s.yaml");
  MapReader root = document.root();
  EXPECT_EQ(root.optional_map("terrain").number("friction", 1.0), 1.0);
  const ConfigError error = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 3);
  EXPECT_EQ(error.message, "unknown key 'frictoin' in 'terrain' (did you mean 'friction'?)");
}

TEST(MapReader, UnknownKeyWithoutACloseMatchListsTheKnownKeys) {
  const Document document = Document::parse("zzz: 1\n", "s.yaml");
  MapReader root = document.root();
  root.number("duration", 1.0);
  root.string("name", "walk");
  const ConfigError error = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(error.message, "unknown key 'zzz' (known keys: 'duration', 'name')");
}

TEST(MapReader, WrongTypeIsReportedAtTheValue) {
  const ConfigError error = number_error("duration: abc\n");
  EXPECT_EQ(std::string(error.what()), "s.yaml:1:11: error: expected a number, got 'abc'");
}

TEST(MapReader, QuotedNumbersAndBooleansAreNotNumbers) {
  EXPECT_EQ(number_error("duration: '5'\n").message,
            "expected a number, got the quoted string '5'");
  EXPECT_EQ(number_error("duration: true\n").message, "expected a number, got 'true'");
  EXPECT_EQ(number_error("duration: [1]\n").message, "expected a number, got a sequence");
}

TEST(MapReader, OutOfRangeNamesTheBound) {
  const ConfigError error = number_error("duration: -1\n", Range::above(0.0));
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 11);
  EXPECT_EQ(error.message, "expected duration > 0, got -1");
}

TEST(MapReader, ZeroIsOutsideAnOpenLowerBound) {
  EXPECT_EQ(number_error("duration: 0\n", Range::above(0.0)).message,
            "expected duration > 0, got 0");
}

TEST(MapReader, TwoSidedRangeIsDescribedWithBothBounds) {
  const Document document = Document::parse("friction: 3\n", "s.yaml");
  const ConfigError error = expect_config_error(
      [&] { document.root().number_in("friction", 1.0, Range::closed(0.0, 2.0)); });
  EXPECT_EQ(error.column, 11);  // "friction: " is 10 characters
  EXPECT_EQ(error.message, "expected 0 <= friction <= 2, got 3");
}

TEST(MapReader, NanAndInfinityAreRejected) {
  const ConfigError nan = number_error("duration: .nan\n", Range::above(0.0));
  EXPECT_EQ(nan.line, 1);
  EXPECT_EQ(nan.column, 11);
  EXPECT_EQ(nan.message, "expected a finite number, got .nan");
  EXPECT_EQ(number_error("duration: -.inf\n").message, "expected a finite number, got -.inf");
}

TEST(MapReader, InRangeValueIsReturned) {
  const Document document = Document::parse("duration: 2.5\n", "s.yaml");
  EXPECT_EQ(document.root().number_in("duration", Range::above(0.0)), 2.5);
}

TEST(MapReader, MissingRequiredKeyIsReportedAtTheParentMap) {
  // The "terrain" map starts at its first key, "kind", on line 3, column 3.
  const Document document = Document::parse("model: cat.yaml\nterrain:\n  kind: flat\n", "s.yaml");
  const ConfigError error =
      expect_config_error([&] { document.root().map("terrain").number("friction"); });
  EXPECT_EQ(std::string(error.what()),
            "s.yaml:3:3: error: missing required key 'friction' in 'terrain'");
}

TEST(MapReader, MissingRequiredTopLevelKeyIsReportedAtTheTopMap) {
  const Document document = Document::parse("\n\nname: walk\n", "s.yaml");
  const ConfigError error = expect_config_error([&] { document.root().number("duration"); });
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 1);
  EXPECT_EQ(error.message, "missing required key 'duration'");
}

TEST(MapReader, EmptyValueIsReportedAtItsKey) {
  const Document document = Document::parse("name: x\nduration:\n", "s.yaml");
  const ConfigError error = expect_config_error([&] { document.root().number("duration"); });
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 1);
  EXPECT_EQ(error.message, "expected a number, got nothing");
}

TEST(MapReader, IntegersBooleansAndChoices) {
  const Document document = Document::parse(
      "steps: 40\nrender: false\nreflex: none\nhalf: 2.5\nyes_no: yes\nmode: postur\n", "s.yaml");
  MapReader root = document.root();
  EXPECT_EQ(root.integer("steps"), 40);
  EXPECT_FALSE(root.boolean("render"));
  EXPECT_EQ(root.choice("reflex", {"posture", "none"}), "none");
  EXPECT_EQ(expect_config_error([&] { root.integer("half"); }).message,
            "expected an integer, got '2.5'");
  EXPECT_EQ(expect_config_error([&] { root.boolean("yes_no"); }).message,
            "expected true or false, got 'yes'");
  const ConfigError choice = expect_config_error([&] {
    root.choice("mode", "posture", {"posture", "none"});
  });
  EXPECT_EQ(choice.line, 6);
  EXPECT_EQ(choice.column, 7);
  EXPECT_EQ(choice.message,
            "expected one of 'posture', 'none', got 'postur' (did you mean 'posture'?)");
}

TEST(MapReader, FixedLengthNumberSequences) {
  const Document document =
      Document::parse("gravity: [0, 0, -9.81]\nshort: [0, -9.81]\nbad: [0, x, 1]\n", "s.yaml");
  MapReader root = document.root();
  const std::array<double, 3> gravity = root.numbers<3>("gravity");
  EXPECT_EQ(gravity[2], -9.81);
  const ConfigError short_error = expect_config_error([&] { root.numbers<3>("short"); });
  EXPECT_EQ(short_error.line, 2);
  EXPECT_EQ(short_error.column, 8);  // the '[' after "short: "
  EXPECT_EQ(short_error.message, "expected a sequence of 3 numbers, got 2");
  // "bad: [0, x": b1 a2 d3 :4 space5 [6 07 ,8 space9 x10.
  const ConfigError element_error = expect_config_error([&] { root.numbers("bad"); });
  EXPECT_EQ(element_error.line, 3);
  EXPECT_EQ(element_error.column, 10);
  EXPECT_EQ(element_error.message, "expected a number, got 'x'");
  EXPECT_EQ(root.numbers("absent", {1.0, 2.0}), (std::vector<double>{1.0, 2.0}));
}

TEST(MapReader, ListOfMapsChecksEachElement) {
  const std::string text = "perturbations:\n  - {t: 1, force: 5}\n  - {t: 2, forse: 6}\n";
  const Document document = Document::parse(text, "s.yaml");
  MapReader root = document.root();
  double total_time = 0.0;
  for (MapReader perturbation : root.list_of_maps("perturbations")) {
    total_time += perturbation.number("t");
    perturbation.number("force", 0.0);
  }
  EXPECT_EQ(total_time, 3.0);
  // "  - {t: 2, forse": spaces 1-2, '-' 3, space 4, '{' 5, t 6, ':' 7, space 8, '2' 9, ',' 10,
  // space 11, 'f' 12.
  const ConfigError error = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 12);
  EXPECT_EQ(error.message, "unknown key 'forse' in 'perturbations[1]' (did you mean 'force'?)");
}

TEST(MapReader, KeysOfANameMapCountAsRead) {
  const Document document = Document::parse("muscles:\n  IP: 1\n  VA: 2\n", "s.yaml");
  MapReader root = document.root();
  MapReader muscles = root.map("muscles");
  EXPECT_EQ(muscles.keys(), (std::vector<std::string>{"IP", "VA"}));
  EXPECT_EQ(muscles.number("VA"), 2.0);
  EXPECT_NO_THROW(root.finish());
}

TEST(MapReader, ScalarWhereAMappingIsExpected) {
  const ConfigError error =
      expect_config_error([] { Document::parse("terrain: 5\n", "s.yaml").root().map("terrain"); });
  EXPECT_EQ(error.column, 10);
  EXPECT_EQ(error.message, "expected a mapping under 'terrain', got '5'");
}

TEST(MapReader, RelativePathsResolveAgainstTheNamingFile) {
  ScratchDirectory scratch;
  const auto model = scratch.write("models/cat.yaml", "mass: 3.0\n");
  const auto scenario = scratch.write("scenarios/walk.yaml", "model: ../models/cat.yaml\n");
  const Document document = Document::load(scenario);
  MapReader root = document.root();
  const std::filesystem::path resolved = root.path("model");
  EXPECT_EQ(resolved, model.lexically_normal());
  EXPECT_EQ(Document::load(resolved).root().number("mass"), 3.0);
}

TEST(MapReader, MissingReferencedFileIsReportedAtTheNamingValue) {
  ScratchDirectory scratch;
  const auto scenario = scratch.write("walk.yaml", "name: w\nmodel: nothere.yaml\n");
  const Document document = Document::load(scenario);
  const ConfigError error = expect_config_error([&] { document.root().path("model"); });
  EXPECT_EQ(error.file, scenario.string());
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 8);  // after "model: "
  EXPECT_EQ(error.message, "file not found: " + (scratch.path() / "nothere.yaml").string());
}

TEST(MapReader, OutputPathsNeedNotExist) {
  const Document document = Document::parse("out: runs/a\n", "/tmp/cfg/s.yaml");
  EXPECT_EQ(document.root().path("out", PathCheck::may_be_missing),
            std::filesystem::path("/tmp/cfg/runs/a"));
}

TEST(MapReader, FinishPassesWhenEveryKeyWasRead) {
  const std::string text =
      "name: walk\n"
      "description: free text\n"
      "duration: 5.5\n"
      "terrain:\n"
      "  friction: 0.6\n"
      "  kind: flat\n";
  const Document document = Document::parse(text, "s.yaml");
  MapReader root = document.root();
  EXPECT_EQ(root.string("name"), "walk");
  root.ignore("description");
  EXPECT_EQ(root.number_in("duration", Range::above(0.0)), 5.5);
  MapReader terrain = root.map("terrain");
  EXPECT_EQ(terrain.number("friction"), 0.6);
  EXPECT_EQ(terrain.choice("kind", {"flat", "slope"}), "flat");
  EXPECT_NO_THROW(root.finish());
}

TEST(MapReader, FinishSeesKeysReadThroughAnotherRootView) {
  const Document document = Document::parse("duration: 1\n", "s.yaml");
  document.root().number("duration");
  EXPECT_NO_THROW(document.root().finish());
}

TEST(MapReader, CustomFailuresPointAtTheValue) {
  const Document document = Document::parse("legs: [LF, XX]\n", "s.yaml");
  MapReader root = document.root();
  EXPECT_EQ(root.strings("legs"), (std::vector<std::string>{"LF", "XX"}));
  const ConfigError error =
      expect_config_error([&] { root.fail_at_element("legs", 1, "unknown leg 'XX'"); });
  EXPECT_EQ(error.column, 12);  // "legs: [LF, " is 11 characters
  EXPECT_EQ(expect_config_error([&] { root.fail("legs", "bad legs"); }).column, 7);
}

}  // namespace
}  // namespace felis::config
