// `base:` files: merge rules, paths relative to the including file, cycles, and errors that name
// the file (and line:col) a value was written in.
#include "scenarios/config/base_file.hpp"

#include <gtest/gtest.h>

#include "scenarios/config/config_test_support.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"

namespace felis::config {
namespace {

using testing::expect_config_error;
using testing::ScratchDirectory;

// Line 1 "name: base"; line 2 "torso:"; line 3 "  mass: 3.3" (value at column 9);
// line 4 "  size: [1, 2, 3]"; line 5 "legs: [a, b, c]"; line 6 "muscles: {x: 1, y: 2}".
const char* const kBase =
    "name: base\n"
    "torso:\n"
    "  mass: 3.3\n"
    "  size: [1, 2, 3]\n"
    "legs: [a, b, c]\n"
    "muscles: {x: 1, y: 2}\n";

TEST(BaseFile, MapsMergeKeyByKeyAndOtherValuesReplace) {
  ScratchDirectory scratch;
  scratch.write("cat.yaml", kBase);
  const auto file = scratch.write("walking.yaml",
                                  "base: cat.yaml\n"
                                  "name: walking\n"
                                  "torso: {mass: 4.4}\n"
                                  "legs: [d]\n"
                                  "muscles: {y: 20, z: 30}\n");
  const Document document = Document::load(file);
  MapReader root = document.root();
  EXPECT_EQ(root.string("name"), "walking");
  MapReader torso = root.map("torso");
  EXPECT_EQ(torso.number("mass"), 4.4);
  EXPECT_EQ(torso.numbers("size"), (std::vector<double>{1, 2, 3}));  // kept from the base
  EXPECT_EQ(root.strings("legs"), std::vector<std::string>{"d"});    // a sequence replaces
  MapReader muscles = root.map("muscles");
  // The base's keys in the base's order, then the new key.
  EXPECT_EQ(muscles.keys(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(muscles.number("x"), 1.0);
  EXPECT_EQ(muscles.number("y"), 20.0);
  EXPECT_EQ(muscles.number("z"), 30.0);
  EXPECT_FALSE(root.has("base"));  // consumed by the merge: no reader needs to know it
  root.finish();
}

TEST(BaseFile, AnEmptyValueReplacesAMapping) {
  ScratchDirectory scratch;
  scratch.write("cat.yaml", kBase);
  const Document document = Document::load(scratch.write("w.yaml", "base: cat.yaml\nmuscles:\n"));
  const ConfigError error = expect_config_error([&] { document.root().map("muscles"); });
  EXPECT_EQ(error.message, "expected a mapping under 'muscles', got nothing");
}

TEST(BaseFile, PathIsRelativeToTheIncludingFileAndChainsWork) {
  ScratchDirectory scratch;
  scratch.write("models/cat.yaml", kBase);
  scratch.write("models/strong/strong.yaml", "base: ../cat.yaml\nmuscles: {x: 2}\n");
  const auto file =
      scratch.write("experiments/e.yaml", "base: ../models/strong/strong.yaml\nname: e\n");
  MapReader root = Document::load(file).root();
  EXPECT_EQ(root.string("name"), "e");
  EXPECT_EQ(root.map("muscles").number("x"), 2.0);
  EXPECT_EQ(root.map("muscles").number("y"), 2.0);
  EXPECT_EQ(root.map("torso").number("mass"), 3.3);
}

TEST(BaseFile, AnErrorInABaseValueNamesTheBaseFileAndItsLineAndColumn) {
  ScratchDirectory scratch;
  const auto base = scratch.write("cat.yaml", "name: base\ntorso:\n  mass: heavy\n");
  const auto file = scratch.write("w.yaml", "base: cat.yaml\nname: w\ntorso: {size: [1, 2, 3]}\n");
  const Document document = Document::load(file);
  const ConfigError error =
      expect_config_error([&] { document.root().map("torso").number("mass"); });
  EXPECT_EQ(error.file, base.string());
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 9);
  EXPECT_EQ(error.message, "expected a number, got 'heavy'");
}

TEST(BaseFile, AnErrorTwoBasesDownNamesThatFile) {
  ScratchDirectory scratch;
  const auto deepest = scratch.write("a.yaml", "x: 1\ny: {z: bad}\n");
  scratch.write("b.yaml", "base: a.yaml\nx: 2\n");
  const auto file = scratch.write("c.yaml", "base: b.yaml\nw: 3\n");
  const Document document = Document::load(file);
  const ConfigError error = expect_config_error([&] { document.root().map("y").number("z"); });
  EXPECT_EQ(error.file, deepest.string());
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 8);
}

TEST(BaseFile, AnErrorInTheIncludingFileNamesThatFile) {
  ScratchDirectory scratch;
  scratch.write("cat.yaml", kBase);
  const auto file = scratch.write("w.yaml", "base: cat.yaml\ntorso:\n  mass: -1\n");
  const Document document = Document::load(file);
  const ConfigError error = expect_config_error(
      [&] { document.root().map("torso").number_in("mass", Range::above(0.0)); });
  EXPECT_EQ(error.file, file.string());
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 9);
}

TEST(BaseFile, AnUnknownKeyInTheBaseIsReportedInTheBase) {
  ScratchDirectory scratch;
  const auto base = scratch.write("cat.yaml", "name: c\ntorso:\n  mass: 1\n  colour: red\n");
  const auto file = scratch.write("w.yaml", "base: cat.yaml\ntorso: {mass: 2}\n");
  const Document document = Document::load(file);
  MapReader root = document.root();
  root.string("name");
  root.map("torso").number("mass");
  const ConfigError error = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(error.file, base.string());
  EXPECT_EQ(error.line, 4);
  EXPECT_EQ(error.column, 3);
  EXPECT_EQ(error.message, "unknown key 'colour' in 'torso' (known keys: 'mass')");
}

TEST(BaseFile, AMissingKeyInAMapOnlyTheBaseHasIsReportedAtThatMap) {
  ScratchDirectory scratch;
  const auto base = scratch.write("cat.yaml", "name: c\nlegs:\n  fore: {a: 1}\n");
  const Document document = Document::load(scratch.write("w.yaml", "base: cat.yaml\nx: 1\n"));
  const ConfigError error =
      expect_config_error([&] { document.root().map("legs").map("fore").number("b"); });
  EXPECT_EQ(error.file, base.string());
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 9);
}

TEST(BaseFile, AMissingBaseFileIsReportedAtTheBaseKey) {
  ScratchDirectory scratch;
  const auto file = scratch.write("w.yaml", "name: w\nbase: nothere.yaml\n");
  const ConfigError error = expect_config_error([&] { Document::load(file); });
  EXPECT_EQ(error.file, file.string());
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 7);
  EXPECT_EQ(error.message, "base file not found: " + (scratch.path() / "nothere.yaml").string());
}

TEST(BaseFile, ABaseThatIsNoPathIsAnError) {
  ScratchDirectory scratch;
  const auto file = scratch.write("w.yaml", "base: [a.yaml]\n");
  const ConfigError error = expect_config_error([&] { Document::load(file); });
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 7);
  EXPECT_EQ(error.message, "expected the path of a base file, got a sequence");
}

TEST(BaseFile, ACycleIsAnErrorAtTheBaseKeyThatClosesIt) {
  ScratchDirectory scratch;
  const auto a = scratch.write("a.yaml", "base: b.yaml\nx: 1\n");
  const auto b = scratch.write("b.yaml", "y: 2\nbase: a.yaml\n");
  const ConfigError error = expect_config_error([&] { Document::load(a); });
  EXPECT_EQ(error.file, b.string());
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 7);
  EXPECT_NE(error.message.find("base files form a cycle: "), std::string::npos) << error.message;
}

TEST(BaseFile, AFileThatIsItsOwnBaseIsACycle) {
  ScratchDirectory scratch;
  const auto a = scratch.write("a.yaml", "base: ./a.yaml\n");
  const ConfigError error = expect_config_error([&] { Document::load(a); });
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 7);
  EXPECT_NE(error.message.find("cycle"), std::string::npos) << error.message;
}

TEST(BaseFile, ASyntaxErrorInTheBaseNamesTheBase) {
  ScratchDirectory scratch;
  const auto base = scratch.write("cat.yaml", "a: 1\nb: [1, 2\n");
  const ConfigError error =
      expect_config_error([&] { Document::load(scratch.write("w.yaml", "base: cat.yaml\n")); });
  EXPECT_EQ(error.file, base.string());
  EXPECT_EQ(error.line, 2);
}

TEST(BaseFile, APathWrittenInTheBaseResolvesAgainstTheBaseDirectory) {
  ScratchDirectory scratch;
  scratch.write("models/params.yaml", "p: 1\n");
  scratch.write("models/cat.yaml", "params: params.yaml\n");
  const Document document =
      Document::load(scratch.write("w.yaml", "base: models/cat.yaml\nname: w\n"));
  EXPECT_EQ(document.root().path("params"), scratch.path() / "models/params.yaml");
}

TEST(BaseFile, AnOverrideOfABaseValueIsReportedAtThatValueInTheBase) {
  ScratchDirectory scratch;
  const auto base = scratch.write("cat.yaml", kBase);
  Document document = Document::load(scratch.write("w.yaml", "base: cat.yaml\nname: w\n"));
  apply_overrides(document, {"torso.mass=abc"});
  const ConfigError error =
      expect_config_error([&] { document.root().map("torso").number("mass"); });
  EXPECT_EQ(error.file, base.string());
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 9);
  EXPECT_EQ(error.message, "expected a number, got 'abc' (from --set torso.mass=abc)");
}

TEST(NestedOverrides, ReachIntoTheNamedDocumentAndQuoteTheArgumentAsTyped) {
  const OverrideSplit split = split_overrides(
      {"duration=5", "model=other.yaml", "model.torso.mass=4.4", "models.x=1"}, "model");
  EXPECT_EQ(split.own, (std::vector<std::string>{"duration=5", "model=other.yaml", "models.x=1"}));
  EXPECT_EQ(split.nested, std::vector<std::string>{"model.torso.mass=4.4"});

  Document model = Document::parse(kBase, "cat.yaml");
  apply_nested_overrides(model, split.nested);
  EXPECT_EQ(model.root().map("torso").number("mass"), 4.4);

  Document bad = Document::parse(kBase, "cat.yaml");
  apply_nested_overrides(bad, {"model.torso.mas=1"});
  MapReader torso = bad.root().map("torso");
  torso.number("mass");
  torso.numbers("size");
  const ConfigError error = expect_config_error([&] { torso.finish(); });
  EXPECT_EQ(error.file, "cat.yaml");
  EXPECT_NE(error.message.find("(from --set model.torso.mas=1)"), std::string::npos)
      << error.message;
}

}  // namespace
}  // namespace felis::config
