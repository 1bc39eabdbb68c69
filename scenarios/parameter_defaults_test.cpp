#include "scenarios/parameter_defaults.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace felis::scenarios {
namespace {

// configs/params/paper.yaml is generated from the parameter list, never edited by hand: the
// committed file must be exactly what `felis params --write-defaults` writes.
TEST(DefaultParameterFile, IsTheCommittedPaperYaml) {
  const std::filesystem::path paper =
      std::filesystem::path(FELIS_SOURCE_DIR) / "configs/params/paper.yaml";
  std::ifstream file(paper, std::ios::binary);
  ASSERT_TRUE(file) << paper;
  std::stringstream committed;
  committed << file.rdbuf();
  EXPECT_EQ(committed.str(), default_parameter_file())
      << "configs/params/paper.yaml differs from the parameter list: run "
         "`felis params --write-defaults configs/params/paper.yaml` and review the diff";
}

}  // namespace
}  // namespace felis::scenarios
