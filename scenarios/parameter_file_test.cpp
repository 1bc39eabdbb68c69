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

// Under shared_table_rows: independent the second symbol of each two-symbol Table I row must carry
// a range; the error stands at its entry (or at the option when the file omits it).
TEST(ParameterFile, IndependentRowWithoutRangeIsAnErrorAtItsLine) {
  const auto file = std::filesystem::temp_directory_path() / "felis_independent_params.yaml";
  const std::string ranged_rows =
      "  G_BFA_LS: {value: 238.2, range: [200, 400]}\n"
      "  G_IP_LS: {value: 238.2, range: [200, 400]}\n"
      "  G_BFA_L: {value: 1080, range: [300, 1100]}\n"
      "  G_IP_L: {value: 1080, range: [300, 1100]}\n"
      "  G_EF_L: {value: 543.8, range: [200, 800]}\n"
      "  G_EE_L: {value: 543.8, range: [200, 800]}\n"
      "  G_BFP_F: {value: 3.51, range: [3.5, 8.5]}\n"
      "  G_VA_F: {value: 3.51, range: [3.5, 8.5]}\n"
      "  G_BFA_F: {value: 3.455, range: [0.5, 3.5]}\n"
      "  G_IP_F: {value: 3.455, range: [0.5, 3.5]}\n"
      "  G_SF_Y: {value: 0.009, range: [0, 1]}\n"
      "  G_SE_Y: {value: 0.009, range: [0, 1]}\n"
      "  G_EF_Y: {value: 0.017, range: [0, 1]}\n"
      "  G_EE_Y: {value: 0.017, range: [0, 1]}\n"
      "  G_WF_Y: {value: 0.095, range: [0, 1]}\n"
      "  G_WE_Y: {value: 0.095, range: [0, 1]}\n";
  const std::string sf_row = "  G_SF_L: {value: 95, range: [50, 150]}\n";
  // Every second symbol ranged: loads, 18 free.
  std::ofstream(file) << "parameters:\n"
                      << ranged_rows << sf_row << "  G_SE_L: {value: 50.2, range: [50, 150]}\n"
                      << "options:\n  shared_table_rows: independent\n";
  EXPECT_EQ(load_parameter_file(file).free_parameters().size(), 18u);
  // G_SE_L (line 19) without a range: an error there, naming the row's range.
  std::ofstream(file) << "parameters:\n"
                      << ranged_rows << sf_row << "  G_SE_L: {value: 50.2}\n"
                      << "options:\n  shared_table_rows: independent\n";
  try {
    load_parameter_file(file);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line, 19) << e.what();
    EXPECT_EQ(e.column, 11) << e.what();  // the entry: "  G_SE_L: {" (error at the map)
    EXPECT_NE(std::string(e.what()).find("G_SE_L"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[50, 150]"), std::string::npos) << e.what();
  }
  // G_SE_L not listed at all: the error stands at the option (line 20).
  std::ofstream(file) << "parameters:\n"
                      << ranged_rows << sf_row << "options:\n  shared_table_rows: independent\n";
  try {
    load_parameter_file(file);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line, 20) << e.what();
    EXPECT_NE(std::string(e.what()).find("G_SE_L is not listed"), std::string::npos) << e.what();
  }
  // The whole row fixed (G_SF_L and G_SE_L both without a range): loads, 16 free.
  std::ofstream(file) << "parameters:\n"
                      << ranged_rows << "  G_SF_L: {value: 95}\n  G_SE_L: {value: 50.2}\n"
                      << "options:\n  shared_table_rows: independent\n";
  EXPECT_EQ(load_parameter_file(file).free_parameters().size(), 16u);
  // The same file tied: the second symbol copies the first, no range needed.
  std::ofstream(file) << "parameters:\n" << ranged_rows << sf_row << "  G_SE_L: {value: 50.2}\n";
  EXPECT_NO_THROW(load_parameter_file(file));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace felis::scenarios
