#include "scenarios/config/scalar_syntax.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace felis::config {
namespace {

TEST(ParseYamlNumber, ReadsIntegersAndFloatsOfTheCoreSchema) {
  EXPECT_EQ(parse_yaml_number("1"), 1.0);
  EXPECT_EQ(parse_yaml_number("-2.5e3"), -2500.0);
  EXPECT_EQ(parse_yaml_number("+.5"), 0.5);
  EXPECT_EQ(parse_yaml_number("1."), 1.0);
  EXPECT_EQ(parse_yaml_number("0.6"), 0.6);
}

TEST(ParseYamlNumber, ReadsInfinityAndNan) {
  EXPECT_EQ(parse_yaml_number(".inf"), INFINITY);
  EXPECT_EQ(parse_yaml_number("-.Inf"), -INFINITY);
  ASSERT_TRUE(parse_yaml_number(".nan").has_value());
  EXPECT_TRUE(std::isnan(*parse_yaml_number(".nan")));
}

TEST(ParseYamlNumber, RejectsWhatYamlReadsAsText) {
  for (const char* text : {"abc", "1.2.3", "0x10", "", "true", "1_000", "nan", "5 m"}) {
    EXPECT_FALSE(parse_yaml_number(text).has_value()) << text;
  }
}

TEST(ParseYamlInteger, ReadsDecimalIntegersOnly) {
  EXPECT_EQ(parse_yaml_integer("42"), 42);
  EXPECT_EQ(parse_yaml_integer("-7"), -7);
  EXPECT_EQ(parse_yaml_integer("+3"), 3);
  EXPECT_FALSE(parse_yaml_integer("2.5").has_value());
  EXPECT_FALSE(parse_yaml_integer("1e3").has_value());
  EXPECT_FALSE(parse_yaml_integer("99999999999999999999").has_value());  // > 2^63
}

TEST(ParseYamlBoolean, AcceptsTrueAndFalseOnly) {
  EXPECT_EQ(parse_yaml_boolean("true"), true);
  EXPECT_EQ(parse_yaml_boolean("False"), false);
  for (const char* text : {"yes", "no", "on", "off", "1", "0", "y"}) {
    EXPECT_FALSE(parse_yaml_boolean(text).has_value()) << text;
  }
}

}  // namespace
}  // namespace felis::config
