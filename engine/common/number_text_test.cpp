#include "engine/common/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace felis {
namespace {

TEST(NumberText, ShortestTextThatReadsBack) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(2.0), "2");
  EXPECT_EQ(number_text(-0.5), "-0.5");
  EXPECT_EQ(number_text(1e-5), "1e-05");
  // 0.1 + 0.2 is not 0.3: 17 significant digits are needed to tell them apart.
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(number_text(1.0 / 3.0), "0.3333333333333333");  // 16 digits suffice
}

TEST(NumberText, RoundTripsExactly) {
  for (double v : {1.0 / 3.0, std::sqrt(2.0), 6.02214076e23, 4.9e-324, -1.7976931348623157e308,
                   std::numeric_limits<double>::min()}) {
    EXPECT_EQ(std::strtod(number_text(v).c_str(), nullptr), v) << number_text(v);
  }
}

TEST(NumberText, AppendAddsTheSameText) {
  std::string out = "x=";
  append_number_text(out, 0.25);
  EXPECT_EQ(out, "x=0.25");
}

TEST(YamlNumberText, NonFiniteInYamlSpelling) {
  EXPECT_EQ(yaml_number_text(std::nan("")), ".nan");
  EXPECT_EQ(yaml_number_text(INFINITY), ".inf");
  EXPECT_EQ(yaml_number_text(-INFINITY), "-.inf");
  EXPECT_EQ(yaml_number_text(0.1), "0.1");
}

}  // namespace
}  // namespace felis
