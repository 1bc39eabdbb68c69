#include "scenarios/parameter_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "scenarios/config/config_error.hpp"

namespace felis::scenarios {
namespace {

const std::filesystem::path kPaper =
    std::filesystem::path(FELIS_SOURCE_DIR) / "configs/params/paper.yaml";

TEST(ParameterFile, PaperTableIAsPrinted) {
  const ParameterFile f = load_parameter_file(kPaper);
  // The paper: "There are 32 parameters to be optimized".
  EXPECT_EQ(f.free_parameters().size(), 32u);
  // Table I's optimised values.
  EXPECT_DOUBLE_EQ(f.params.G_BFA_L, 1080.0);
  EXPECT_DOUBLE_EQ(f.params.psi_2_F, 32.120);
  EXPECT_DOUBLE_EQ(f.params.C_EE, 0.73);
  EXPECT_DOUBLE_EQ(f.params.l_off_SF, 0.000073);
}

TEST(ParameterFile, FormatThenLoadRoundTrips) {
  const ParameterFile f = load_parameter_file(kPaper);
  std::vector<double> values;
  for (const ParameterEntry& e : f.free_parameters())
    values.push_back(0.25 * e.lower + 0.75 * e.upper);
  const auto file = std::filesystem::temp_directory_path() / "felis_roundtrip_params.yaml";
  std::ofstream(file) << format_parameter_file(f, values, "round trip\nsecond line");
  const ParameterFile g = load_parameter_file(file);
  const auto a = f.free_parameters(), b = g.free_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_NEAR(b[i].value, values[i], 1e-9 * std::abs(values[i]) + 1e-15);
    EXPECT_EQ(a[i].lower, b[i].lower);
    EXPECT_EQ(a[i].paper, b[i].paper);
  }
  EXPECT_EQ(f.options, g.options);
  std::filesystem::remove(file);
}

TEST(ParameterFile, UnknownNameIsAnErrorWithSuggestion) {
  const auto file = std::filesystem::temp_directory_path() / "felis_bad_params.yaml";
  std::ofstream(file) << "parameters:\n  G_BFA_F: {value: 1}\n  G_BFA_LL: {value: 2}\n";
  try {
    load_parameter_file(file);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "parameters:\n  G_BFA_F: {value: 9, range: [0.5, 3.5]}\n";
  try {
    load_parameter_file(file);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line, 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("inside its range"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace felis::scenarios
