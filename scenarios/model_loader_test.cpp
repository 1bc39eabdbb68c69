#include "scenarios/model_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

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

// splay_deg is optional (0, the sagittal leg), read in degrees and the same outward angle on both
// sides; a value outside [0, 30] names its line.
TEST(ModelLoader, SplayIsOptionalAndOutwardOnBothSides) {
  EXPECT_DOUBLE_EQ(load_model(kCat).legs[body::LH].splay, 0.0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "felis_splay_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(kCat);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string anchor = "    foot_radius: 0.008  # m, paw pad sphere\n";
  ASSERT_NE(text.find(anchor), std::string::npos);
  auto with_splay = [&](const std::string& value) {
    std::string t = text;
    t.replace(t.find(anchor), anchor.size(), anchor + "    splay_deg: " + value + "\n");
    std::ofstream(dir / "cat.yaml") << t;
    return dir / "cat.yaml";
  };
  const body::ModelSpec m = load_model(with_splay("10"));
  EXPECT_NEAR(m.legs[body::LF].splay, 10 * M_PI / 180, 1e-12);
  EXPECT_NEAR(m.legs[body::RF].splay, 10 * M_PI / 180, 1e-12);  // outward on the right as well
  EXPECT_DOUBLE_EQ(m.legs[body::LH].splay, 0.0);                // the hindlimb's own key
  try {
    load_model(with_splay("45"));
    FAIL() << "splay_deg 45 accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cat.yaml:25"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("splay_deg"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace felis::scenarios
