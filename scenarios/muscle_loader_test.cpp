#include "scenarios/muscle_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "engine/body/model_spec.hpp"
#include "engine/muscle/cat_muscles.hpp"
#include "scenarios/config/config_error.hpp"

namespace felis::scenarios {
namespace {

const std::filesystem::path kCat =
    std::filesystem::path(FELIS_SOURCE_DIR) / "configs/models/cat.yaml";

TEST(MuscleLoader, CatHasTwentyMusclesMirroredAsWritten) {
  const auto set = load_muscles(kCat);
  ASSERT_TRUE(set);
  ASSERT_EQ(set->muscles.size(), 20u);
  // Values as written in configs/models/cat.yaml.
  const muscle::MuscleSpec& va = set->muscles[muscle::muscle_index(body::RH, 3)];
  EXPECT_EQ(va.name, "VA");
  EXPECT_EQ(va.leg, body::RH);
  EXPECT_DOUBLE_EQ(va.params.f_max, 220.0);
  EXPECT_DOUBLE_EQ(va.params.l_opt, 0.025);
  EXPECT_EQ(va.geometry.crossings[0].joint, 1);  // knee
  EXPECT_EQ(va.geometry.crossings[0].sign, -1);
  const muscle::MuscleSpec& bfp = set->muscles[muscle::muscle_index(body::LH, 2)];
  EXPECT_EQ(bfp.geometry.num_crossings, 2);  // biarticular: hip and knee
  EXPECT_NEAR(bfp.geometry.crossings[1].phi_ref, M_PI / 2, 1e-12);
}

// engine/muscle keeps a built-in copy of the cat's muscles for its own tests: it must match.
TEST(MuscleLoader, BuiltInCopyMatchesTheModelFile) {
  const auto set = load_muscles(kCat);
  const muscle::MuscleSetSpec copy = muscle::default_cat_muscle_set();
  ASSERT_EQ(copy.muscles.size(), set->muscles.size());
  for (std::size_t i = 0; i < copy.muscles.size(); ++i) {
    const auto &a = set->muscles[i], &b = copy.muscles[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_DOUBLE_EQ(a.params.f_max, b.params.f_max) << a.name;
    EXPECT_DOUBLE_EQ(a.params.l_opt, b.params.l_opt) << a.name;
    EXPECT_DOUBLE_EQ(a.params.l_slack, b.params.l_slack) << a.name;
    EXPECT_DOUBLE_EQ(a.params.v_max, b.params.v_max) << a.name;
    ASSERT_EQ(a.geometry.num_crossings, b.geometry.num_crossings) << a.name;
    for (int c = 0; c < a.geometry.num_crossings; ++c) {
      EXPECT_EQ(a.geometry.crossings[c].joint, b.geometry.crossings[c].joint) << a.name;
      EXPECT_DOUBLE_EQ(a.geometry.crossings[c].r, b.geometry.crossings[c].r) << a.name;
      EXPECT_EQ(a.geometry.crossings[c].sign, b.geometry.crossings[c].sign) << a.name;
      EXPECT_NEAR(a.geometry.crossings[c].phi_ref, b.geometry.crossings[c].phi_ref, 1e-12);
    }
  }
}

TEST(MuscleLoader, BadSignNamesItsLine) {
  std::ifstream in(kCat);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "phi_ref_deg: 90.0, phi_max_deg: 90.0, sign: -1}";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "phi_ref_deg: 90.0, phi_max_deg: 90.0, sign: 2}");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const auto file = std::filesystem::temp_directory_path() / "felis_bad_sign_cat.yaml";
  std::ofstream(file) << text;
  try {
    load_muscles(file);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find("+1 or -1"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace felis::scenarios
