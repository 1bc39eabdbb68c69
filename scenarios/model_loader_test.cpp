#include "scenarios/model_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/body/cat_body.hpp"

namespace felis::scenarios {
namespace {

const std::filesystem::path kCat =
    std::filesystem::path(FELIS_SOURCE_DIR) / "configs/models/cat.yaml";

TEST(ModelLoader, CatMassAndLengthsEqualTheFile) {
  const body::ModelSpec m = load_model(kCat);
  // Values as written in configs/models/cat.yaml.
  const double fore = 0.092 + 0.043 + 0.0094, hind = 0.125 + 0.062 + 0.0175;
  EXPECT_NEAR(m.total_mass(), 3.30 + 2 * fore + 2 * hind, 1e-12);
  EXPECT_NEAR(m.total_mass(), 4.0, 0.01);  // "a domestic cat of about 4 kg"
  EXPECT_DOUBLE_EQ(m.legs[body::LF].segments[0].length, 0.0957);
  EXPECT_DOUBLE_EQ(m.legs[body::RF].segments[1].length, 0.0848);
  EXPECT_DOUBLE_EQ(m.legs[body::LH].segments[0].length, 0.1042);
  EXPECT_DOUBLE_EQ(m.legs[body::RH].segments[2].length, 0.065);
  EXPECT_NEAR(m.legs[body::LH].joints[1].reference, 90 * M_PI / 180, 1e-12);
  // Right legs mirror the left ones.
  EXPECT_DOUBLE_EQ(m.legs[body::RF].attachment[1], -m.legs[body::LF].attachment[1]);
  EXPECT_EQ(m.legs[body::RH].name, "RH");
  // The built body carries the same mass.
  body::CatBody cat(m, body::WorldSpec{});
  EXPECT_NEAR(cat.total_mass(), m.total_mass(), 1e-12);
}

}  // namespace
}  // namespace felis::scenarios
