#include "engine/optimize/output_files.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace felis::optimize {
namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FormatNumber, ShortestExactText) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(-2.5e-7), "-2.5e-07");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::strtod(format_number(third).c_str(), nullptr), third);
}

TEST(GenerationFileName, FourDigits) {
  EXPECT_EQ(generation_file_name(0), "gen_0000.csv");
  EXPECT_EQ(generation_file_name(37), "gen_0037.csv");
  EXPECT_EQ(generation_file_name(200), "gen_0200.csv");
}

TEST(FormatPopulationCsv, HeaderNamesThenRows) {
  const std::string csv = format_population_csv({"a", "b"}, {"F1", "F2"}, {{0.5, 1.0}, {0.25, 2.0}},
                                                {{1.0, 2.0}, {3.0, 0.5}}, {0, 1});
  EXPECT_EQ(csv,
            "index,a,b,F1,F2,rank\n"
            "0,0.5,1,1,2,0\n"
            "1,0.25,2,3,0.5,1\n");
}

TEST(FormatPopulationCsv, SelectedRowsInGivenOrder) {
  const std::string csv = format_population_csv({"a"}, {"F1", "F2"}, {{1.0}, {2.0}, {3.0}},
                                                {{1, 1}, {2, 2}, {3, 3}}, {0, 1, 2}, {2, 0});
  EXPECT_EQ(csv, "index,a,F1,F2,rank\n2,3,3,3,2\n0,1,1,1,0\n");
}

TEST(FormatPopulationCsv, OneObjectiveAndMeasures) {
  const std::string csv = format_population_csv({"a"}, {"cost", "walk.speed"}, {{1.0}, {2.0}},
                                                {{4, 0.25}, {3, 0.5}}, {1, 0});
  EXPECT_EQ(csv, "index,a,cost,walk.speed,rank\n0,1,4,0.25,1\n1,2,3,0.5,0\n");
}

TEST(WriteFileAtomically, CreatesFoldersAndReplacesContent) {
  const auto folder = std::filesystem::temp_directory_path() / "felis_output_files_test";
  std::filesystem::remove_all(folder);
  const auto file = folder / "deep" / "x.csv";
  write_file_atomically(file, "first\n");
  EXPECT_EQ(read(file), "first\n");
  write_file_atomically(file, "second\n");
  EXPECT_EQ(read(file), "second\n");
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
}

}  // namespace
}  // namespace felis::optimize
