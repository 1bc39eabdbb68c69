#include "scenarios/summary_writer.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

sim::Summary sample_summary() {
  sim::Summary s;
  s.duration = 20.0;
  s.steady_speed = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits to read back
  s.distance = 1.0 / 3.0;
  s.cost_of_transport = 123456.789e-3;
  s.swing_duration = {0.25, 0.5, 1e-5, 0.0};
  s.short_liftoffs = {0, 3, 1, 7};
  s.gait.phase_offset = {0.25, 0.75, 0.0, 0.5};
  return s;
}

TEST(SummaryWriter, AnyScenarioNameAndEveryNumberReadBackExactly) {
  const sim::Summary s = sample_summary();
  for (const std::string name :
       {"walk", "walk: fast #1", "- [x]", "123", "yes", "null", "'quoted' \"too\"", ""}) {
    const std::string text = format_summary(name, s);
    const YAML::Node y = YAML::Load(text);
    EXPECT_EQ(y["scenario"].as<std::string>(), name) << text;
    EXPECT_EQ(y["steady_speed"].as<double>(), 0.1 + 0.2);
    EXPECT_EQ(y["distance"].as<double>(), 1.0 / 3.0);
    EXPECT_EQ(y["cost_of_transport"].as<double>(), 123456.789e-3);
    EXPECT_EQ(y["swing_duration"]["LH"].as<double>(), 1e-5);
    EXPECT_EQ(y["short_liftoffs"]["RH"].as<int>(), 7);
    EXPECT_EQ(y["phase_offset"]["RF"].as<double>(), 0.75);
    EXPECT_FALSE(y["fell"].as<bool>());
  }
}

TEST(SummaryWriter, HasTheContractKeys) {
  const YAML::Node y = YAML::Load(format_summary("walk", sample_summary()));
  for (const char* key :
       {"steady_speed", "stride_length", "cost_of_transport", "cycle", "survived_fraction",
        "phase_error_max", "speed_fluctuation", "pitch_fluctuation", "forward_window_fraction"})
    EXPECT_TRUE(y[key].IsScalar()) << key;
  for (const char* key : {"swing_duration", "foot_clearance", "short_liftoffs"})
    for (const char* leg : {"LF", "RF", "LH", "RH"}) EXPECT_TRUE(y[key][leg].IsScalar()) << key;
}

// A second, independent reader, when the machine has one (PyYAML; not a dependency of felis).
TEST(SummaryWriter, PythonYamlReadsTheNameBack) {
  if (std::system("python3 -c 'import yaml' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 with PyYAML not installed";
  const fs::path dir = fs::temp_directory_path() / "felis_summary_writer_test";
  fs::create_directories(dir);
  const std::string name = "walk: fast #1";
  std::ofstream(dir / "summary.yaml") << format_summary(name, sample_summary());
  const std::string check =
      "python3 -c \"import sys, yaml; d = yaml.safe_load(open(sys.argv[1])); "
      "sys.exit(0 if d['scenario'] == 'walk: fast #1' and d['steady_speed'] == 0.1 + 0.2 "
      "else 1)\" " +
      (dir / "summary.yaml").string();
  EXPECT_EQ(std::system(check.c_str()), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace felis::scenarios
