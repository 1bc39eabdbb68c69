#include "scenarios/config/yaml_syntax_error.hpp"

#include <gtest/gtest.h>

namespace felis::config {
namespace {

TEST(PositionOfOffset, CountsLinesAndColumnsFromOne) {
  // "ab\ncd": offset 3 is 'c' (line 2, column 1), offset 4 is 'd'.
  EXPECT_EQ(position_of_offset("ab\ncd", 3).line, 2);
  EXPECT_EQ(position_of_offset("ab\ncd", 3).column, 1);
  EXPECT_EQ(position_of_offset("ab\ncd", 4).column, 2);
  // Past the end: clamped to just after the last character.
  EXPECT_EQ(position_of_offset("ab\ncd", 99).line, 2);
  EXPECT_EQ(position_of_offset("ab\ncd", 99).column, 3);
}

TEST(LocateSyntaxError, PointsAtTheUnclosedBracket) {
  // "a: [" -> the '[' is column 4 of line 1; yaml-cpp notices only at the end (offset 9).
  const SyntaxErrorReport report =
      locate_syntax_error("a: [1, 2\n", 9, "end of sequence flow not found");
  EXPECT_EQ(report.mark.line, 1);
  EXPECT_EQ(report.mark.column, 4);
  EXPECT_NE(report.message.find("'[' is never closed"), std::string::npos);
}

TEST(LocateSyntaxError, SkipsBracketsInQuotesAndComments) {
  const std::string text = "a: '[x'  # [y\nb: {c: 1\n";
  // The only real '{' is on line 2 after "b: ", column 4.
  const SyntaxErrorReport report = locate_syntax_error(text, 22, "end of map flow not found");
  EXPECT_EQ(report.mark.line, 2);
  EXPECT_EQ(report.mark.column, 4);
}

TEST(LocateSyntaxError, OtherErrorsKeepYamlCppsPosition) {
  // Offset 7 of "a: 1\n b: 2" is the ':' after " b" on line 2 (column 3).
  const SyntaxErrorReport report = locate_syntax_error("a: 1\n b: 2", 7, "illegal map value");
  EXPECT_EQ(report.mark.line, 2);
  EXPECT_EQ(report.mark.column, 3);
  EXPECT_EQ(report.message, "YAML syntax error: illegal map value");
}

}  // namespace
}  // namespace felis::config
