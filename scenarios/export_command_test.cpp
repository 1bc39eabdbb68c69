#include "scenarios/export_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/config/config_error.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "felis_export_test";
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

TEST(ExportCommand, WritesTheModelsMjcfToTheOutputFile) {
  ExportOptions options;
  options.mjcf_model = std::string(FELIS_SOURCE_DIR) + "/configs/models/cat_walking.yaml";
  options.out = scratch("cat.xml");
  const std::string document = run_export(options);
  std::ifstream in(options.out);
  std::stringstream written;
  written << in.rdbuf();
  EXPECT_EQ(written.str(), document);
  EXPECT_NE(document.find("<mujoco model=\"cat_walking\">"), std::string::npos);
  // cat_walking.yaml's torso mass, as written there.
  EXPECT_NE(document.find("mass=\"3.3\""), std::string::npos);
}

TEST(ExportCommand, BadModelFileIsAConfigErrorAndWritesNothing) {
  ExportOptions options;
  options.mjcf_model = std::string(FELIS_SOURCE_DIR) + "/configs/models/no_such_cat.yaml";
  options.out = scratch("never.xml");
  EXPECT_THROW(run_export(options), config::ConfigError);
  EXPECT_FALSE(fs::exists(options.out));
  // A model with an error inside: reported with its line (the scenario file is not a model).
  options.mjcf_model = std::string(FELIS_SOURCE_DIR) + "/configs/walk.yaml";
  EXPECT_THROW(run_export(options), config::ConfigError);
  EXPECT_FALSE(fs::exists(options.out));
}

}  // namespace
}  // namespace felis::scenarios
