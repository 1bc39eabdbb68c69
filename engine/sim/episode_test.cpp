#include "engine/sim/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "engine/sim/posture_controller.hpp"
#include "engine/sim/test_episode.hpp"

namespace felis::sim {
namespace {

using testing::standing_spec;

TEST(Episode, PostureCatDroppedFrom2cmComesToRestOnItsFeet) {
  const EpisodeSpec spec = standing_spec(3.0);
  PostureController posture(spec.model, PostureGains{});
  const EpisodeResult r = run_episode(spec, posture);
  EXPECT_FALSE(r.summary.fell) << r.summary.fall_reason;
  const Recording& rec = r.recording;
  const std::size_t last = rec.rows() - 1;
  // At rest: the torso no longer moves.
  EXPECT_LT(std::abs(rec.at(last, rec.column("torso_vz"))), 1e-3);
  EXPECT_LT(std::abs(rec.at(last, rec.column("torso_vx"))), 1e-3);
  // Newton: at rest, the four normal forces carry the whole weight m g (within 2 %).
  double grf = 0.0;
  for (const char* leg : body::kLegNames) {
    const double f = rec.at(last, rec.column(std::string(leg) + "_grf"));
    EXPECT_GT(f, 0.0) << leg;
    EXPECT_EQ(rec.at(last, rec.column(std::string(leg) + "_stance")), 1.0) << leg;
    grf += f;
  }
  const double weight = spec.model.total_mass() * spec.world.gravity;
  EXPECT_NEAR(grf, weight, 0.02 * weight);
  EXPECT_NEAR(r.summary.mass, spec.model.total_mass(), 1e-12);
}

TEST(Episode, PassiveCatCollapses) {
  const EpisodeSpec spec = standing_spec(2.0);
  PassiveController passive;
  const EpisodeResult r = run_episode(spec, passive);
  EXPECT_TRUE(r.summary.fell);
  EXPECT_LT(r.summary.t_stop, 2.0);
}

// The gait measures of a cat that stands still after landing (measured from 1 s): no strides, no
// swings, no muscles (the posture harness has no stimulations), and it did not fall.
TEST(Episode, StandingCatHasNoStridesSwingsOrEffort) {
  const EpisodeSpec spec = standing_spec(3.0);
  PostureController posture(spec.model, PostureGains{});
  const EpisodeResult r = run_episode(spec, posture);
  const Summary& s = r.summary;
  ASSERT_FALSE(s.fell);
  EXPECT_EQ(s.survived_fraction, 1.0);
  EXPECT_EQ(s.cycle, 0.0);
  EXPECT_EQ(s.stride_length, 0.0);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(s.swing_duration[leg], 0.0);
    EXPECT_EQ(s.foot_clearance[leg], 0.0);
    EXPECT_EQ(s.short_liftoffs[leg], 0);
  }
  EXPECT_EQ(s.phase_error_max, 0.0);  // no target phase
  EXPECT_EQ(s.cost_of_transport, 0.0);
  // The rms about steady_speed of the recorded torso_vx from measure_from (1 s) on: the landing's
  // settling, a few mm/s.
  const Recording& rec = r.recording;
  double sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < rec.rows(); ++i)
    if (rec.at(i, rec.column("t")) >= 1.0 - 1e-9) {
      const double dv = rec.at(i, rec.column("torso_vx")) - s.steady_speed;
      sq += dv * dv;
      ++n;
    }
  EXPECT_EQ(n, 401);  // 1.000 ... 3.000 s every 5 ms
  EXPECT_NEAR(s.speed_fluctuation, std::sqrt(sq / n), 1e-12);
  EXPECT_LT(s.speed_fluctuation, 0.01);
  // The same window's torso_pitch, about its own mean: a cat that settles rocks by well under a
  // degree (0.0175 rad).
  double pitch_sum = 0.0;
  for (std::size_t i = 0; i < rec.rows(); ++i)
    if (rec.at(i, rec.column("t")) >= 1.0 - 1e-9) pitch_sum += rec.at(i, rec.column("torso_pitch"));
  const double pitch_mean = pitch_sum / n;
  double pitch_sq = 0.0;
  for (std::size_t i = 0; i < rec.rows(); ++i)
    if (rec.at(i, rec.column("t")) >= 1.0 - 1e-9) {
      const double dp = rec.at(i, rec.column("torso_pitch")) - pitch_mean;
      pitch_sq += dp * dp;
    }
  EXPECT_NEAR(s.pitch_fluctuation, std::sqrt(pitch_sq / n), 1e-9);
  EXPECT_LT(s.pitch_fluctuation, 0.0175);
}

// The fallen cat survived t_stop of the 2 s; the toes are recorded for every leg.
TEST(Episode, CollapsedCatSurvivedFractionAndToeColumns) {
  const EpisodeSpec spec = standing_spec(2.0);
  PassiveController passive;
  const EpisodeResult r = run_episode(spec, passive);
  ASSERT_TRUE(r.summary.fell);
  EXPECT_DOUBLE_EQ(r.summary.survived_fraction, r.summary.t_stop / 2.0);
  for (const char* leg : body::kLegNames) {
    EXPECT_GE(r.recording.column(std::string(leg) + "_foot_x"), 0) << leg;
    EXPECT_GE(r.recording.column(std::string(leg) + "_foot_z"), 0) << leg;
  }
  // At t = 0 the hind toes are one end-cap radius (0.009 m) above ground plus the 2 cm drop
  // (the test cat's numbers, engine/body/cat_body_test.cpp).
  EXPECT_NEAR(r.recording.at(0, r.recording.column("LH_foot_z")), 0.009 + 0.02, 1e-9);
}

TEST(Episode, IdenticalRunsAreBitIdentical) {
  EpisodeSpec spec = standing_spec(1.0);
  spec.world.drop_height = 0.05;
  PostureController a(spec.model, PostureGains{}), b(spec.model, PostureGains{});
  const EpisodeResult ra = run_episode(spec, a), rb = run_episode(spec, b);
  ASSERT_EQ(ra.recording.rows(), rb.recording.rows());
  for (std::size_t r = 0; r < ra.recording.rows(); ++r)
    for (std::size_t c = 0; c < ra.recording.columns().size(); ++c)
      ASSERT_EQ(ra.recording.at(r, c), rb.recording.at(r, c)) << r << "," << c;
}

TEST(Episode, FallRule) {
  body::Sensors s;
  s.torso_position = {0, 0, 0.2};
  const std::array<double, 3> up{0, 0, 1};
  EXPECT_EQ(fall_reason(s, 0.24, up), "");
  s.torso_position[2] = 0.11;  // below half of 0.24
  EXPECT_EQ(fall_reason(s, 0.24, up), "torso low");
  s.torso_position[2] = 0.2;
  s.torso_pitch = 0.8;  // > 45 degrees = 0.785 rad
  EXPECT_EQ(fall_reason(s, 0.24, up), "tilt");
  s.torso_pitch = 0.0;
  s.non_foot_contact = true;
  EXPECT_EQ(fall_reason(s, 0.24, up), "body contact");
}

}  // namespace
}  // namespace felis::sim
