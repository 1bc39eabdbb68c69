#include "scenarios/muscle_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "engine/body/model_spec.hpp"
#include "engine/muscle/mtu.hpp"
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

// Activation at which a muscle holds `torque` [N m] isometrically at the reference posture.
double holding_activation(const muscle::MuscleSpec& m, double torque) {
  const double l_mtu = m.params.l_slack + m.params.l_opt;
  const double arm = m.geometry.crossings[0].r * m.geometry.crossings[0].rho;
  double lo = 0.01, hi = 1.0;
  if (muscle::equilibrium_state(m.params, l_mtu, hi).force * arm < torque) return 2.0;  // too weak
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (muscle::equilibrium_state(m.params, l_mtu, mid).force * arm < torque ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The cat's muscles (configs/models/cat.yaml, the one place they are written) hold it standing.
TEST(StandingStrength, StanceMusclesHoldTheCatAtModerateActivation) {
  const auto set = load_muscles(kCat);
  ASSERT_TRUE(set);
  // Joint loads of a foot force F in the reference posture (the brief's geometry): forelimb
  // (F = 11 N) +0.036 F shoulder, -0.019 F elbow, -0.012 F wrist; hindlimb (F = 9 N) +0.063 F knee
  // and -0.022 F ankle. The ankle load is held by the knee-ankle spring, which loads the knee with
  // the same torque, so VA holds (0.063 + 0.022) F.
  struct Need {
    int leg, k;
    double torque;
    const char* what;
  };
  const Need needs[] = {
      {0, 0, 0.036 * 11.0, "SF holds shoulder"},
      {0, 3, 0.019 * 11.0, "EE holds elbow"},
      {0, 4, 0.012 * 11.0, "WF holds wrist"},
      {2, 3, (0.063 + 0.022) * 9.0, "VA holds knee"},
  };
  for (const Need& n : needs) {
    const double a = holding_activation(set->muscles[muscle::muscle_index(n.leg, n.k)], n.torque);
    EXPECT_GE(a, 0.2) << n.what;
    EXPECT_LE(a, 0.5) << n.what;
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
