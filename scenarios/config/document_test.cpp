#include "scenarios/config/document.hpp"

#include <gtest/gtest.h>

#include "scenarios/config/config_test_support.hpp"

namespace felis::config {
namespace {

using testing::expect_config_error;
using testing::ScratchDirectory;

TEST(Document, UnclosedBracketIsReportedAtTheBracket) {
  // Line 2 is "legs: [LF, RF": l=1 e=2 g=3 s=4 :=5 space=6 [=7.
  const ConfigError error = expect_config_error(
      [] { Document::parse("name: walk\nlegs: [LF, RF\nduration: 5\n", "walk.yaml"); });
  EXPECT_EQ(error.file, "walk.yaml");
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 7);
  EXPECT_EQ(std::string(error.what()),
            "walk.yaml:2:7: error: YAML syntax error: '[' is never closed (expected ']')");
}

TEST(Document, BadIndentationIsASyntaxErrorWithAPosition) {
  // " b: 2" is indented under a scalar; yaml-cpp stops at its ':' (line 2, column 3).
  const ConfigError error = expect_config_error([] { Document::parse("a: 1\n b: 2\n", "x.yaml"); });
  EXPECT_EQ(error.line, 2);
  EXPECT_EQ(error.column, 3);
  EXPECT_NE(error.message.find("YAML syntax error"), std::string::npos);
}

TEST(Document, DuplicateKeyIsReportedAtItsSecondOccurrence) {
  const ConfigError error =
      expect_config_error([] { Document::parse("duration: 5\nname: a\nduration: 6\n", "s.yaml"); });
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 1);
  EXPECT_EQ(error.message, "duplicate key 'duration' (first given at line 1)");
}

TEST(Document, DuplicateKeyInANestedMapIsFound) {
  const ConfigError error = expect_config_error(
      [] { Document::parse("terrain:\n  friction: 1\n  friction: 2\n", "s.yaml"); });
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 3);
}

TEST(Document, MissingFileIsReportedWithoutAPosition) {
  ScratchDirectory scratch;
  const std::string missing = (scratch.path() / "nothere.yaml").string();
  const ConfigError error = expect_config_error([&] { Document::load(missing); });
  EXPECT_EQ(error.line, 0);
  EXPECT_EQ(error.message, "file not found: " + missing);
  EXPECT_EQ(std::string(error.what()), missing + ": error: file not found: " + missing);
}

TEST(Document, LoadsAFileAndRemembersItsDirectory) {
  ScratchDirectory scratch;
  const auto file = scratch.write("sub/walk.yaml", "duration: 3\n");
  const Document document = Document::load(file);
  EXPECT_EQ(document.file(), file.string());
  EXPECT_EQ(document.directory(), scratch.path() / "sub");
  EXPECT_EQ(document.root().number("duration"), 3.0);
}

TEST(Document, RejectsASecondDocumentInOneFile) {
  // The second document's root map starts at "b" on line 3.
  const ConfigError error =
      expect_config_error([] { Document::parse("a: 1\n---\nb: 2\n", "s.yaml"); });
  EXPECT_EQ(error.line, 3);
  EXPECT_EQ(error.column, 1);
}

TEST(Document, TopLevelMustBeAMapping) {
  const Document document = Document::parse("- 1\n- 2\n", "s.yaml");
  const ConfigError error = expect_config_error([&] { document.root(); });
  EXPECT_EQ(error.line, 1);
  EXPECT_EQ(error.column, 1);
  EXPECT_EQ(error.message, "expected a mapping of keys at the top level, got a sequence");
}

TEST(Document, EmptyFileReadsAsAllDefaults) {
  const Document document = Document::parse("# only a comment\n", "s.yaml");
  MapReader root = document.root();
  EXPECT_EQ(root.number("duration", 10.0), 10.0);
  EXPECT_NO_THROW(root.finish());
}

}  // namespace
}  // namespace felis::config
