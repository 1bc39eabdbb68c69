// The passive cat dropped in Bullet (CatBody) and in MuJoCo (the exported MJCF), side by side: our
// physics checked against an engine no one here wrote (issue #16 part 4; docs/performance.md,
// "MuJoCo side by side").
#include "bench/mujoco/mujoco_cat.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/body/cat_body.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::mujoco {
namespace {

constexpr double kDuration = 0.5;      // s
constexpr double kSampleEvery = 0.01;  // s
// MuJoCo's default contact time constant (solref[0], s); the export keeps MuJoCo's default.
constexpr double kContactTimeConstant = 0.02;

struct Sample {
  double height, pitch;
};

std::vector<Sample> drop_in_bullet(const body::ModelSpec& model, const body::WorldSpec& world) {
  body::CatBody cat(model, world);
  std::vector<Sample> out;
  const long steps = std::lround(kDuration / world.timestep);
  const long every = std::lround(kSampleEvery / world.timestep);
  for (long i = 1; i <= steps; ++i) {
    cat.step();
    if (i % every == 0) out.push_back({cat.sensors().torso_position[2], cat.sensors().torso_pitch});
  }
  return out;
}

// Also returns, per sample, the deepest contact penetration so far (MuJoCo's contacts sink).
std::vector<Sample> drop_in_mujoco(const body::ModelSpec& model, const body::WorldSpec& world,
                                   std::vector<double>& sink) {
  const MujocoModel mujoco_model(model, world);
  MujocoCat cat(mujoco_model);
  std::vector<Sample> out;
  const long steps = std::lround(kDuration / world.timestep);
  const long every = std::lround(kSampleEvery / world.timestep);
  double deepest = 0.0;
  for (long i = 1; i <= steps; ++i) {
    cat.step();
    deepest = std::max(deepest, cat.deepest_penetration());
    if (i % every == 0) {
      out.push_back({cat.torso_position()[2], cat.torso_pitch()});
      sink.push_back(deepest);
    }
  }
  return out;
}

// configs/walk.yaml's cat and world: 1 ms, friction 0.9, dropped 5 mm onto its feet in the
// reference posture. The joint-limit damping is set to 0 in both engines: with the model's
// 0.02 N m s/rad the forepaw (9.4 g, 4.0e-6 kg m^2 about the wrist) has c dt / I = 5 beyond its
// limit, past explicit Euler's bound of 2, so each time the paw runs into its limit its velocity is
// multiplied by 1 - 5 = -4. Bullet survives that only because btMultiBody clamps joint velocities
// at 100 rad/s; MuJoCo without the clamp blows up at t = 0.161 s. A comparison in that regime
// compares the clamp, not the physics (docs/performance.md). The springs beyond the limits
// (2 N m/rad: omega dt = 0.7 on the paw) and the knee–ankle spring stay.
scenarios::ScenarioSpec passive_walk_cat() {
  scenarios::ScenarioSpec spec =
      scenarios::load_scenario(std::string(FELIS_SOURCE_DIR) + "/configs/walk.yaml");
  for (body::LegSpec& leg : spec.episode.model.legs)
    for (body::JointSpec& joint : leg.joints) joint.limit_damping = 0.0;
  return spec;
}

TEST(MujocoCat, ExportedCatStartsInTheScenariosStartPose) {
  const scenarios::ScenarioSpec spec = passive_walk_cat();
  const MujocoModel model(spec.episode.model, spec.episode.world);
  const MujocoCat cat(model);
  // Torso level at the reference standing height + drop_height, joints at the reference angles.
  const double drop = spec.episode.world.drop_height;
  EXPECT_NEAR(cat.torso_position()[2], body::standing_torso_height(spec.episode.model) + drop,
              1e-12);
  EXPECT_NEAR(cat.torso_pitch(), 0.0, 1e-12);
  for (int leg = 0; leg < body::kNumLegs; ++leg)
    for (int k = 0; k < body::kJointsPerLeg; ++k)
      EXPECT_NEAR(cat.joint_angles()[3 * leg + k], spec.episode.model.legs[leg].joints[k].reference,
                  1e-12);
}

// Zero torques, 0.5 s: the cat folds up, lands on its torso and legs at about 1.5 m/s after
// ~0.16 s and rears back as its feet slide. Torso height and pitch are compared every 10 ms.
//
// Tolerances, from the two physical differences between the engines, each bounded independently
// of the comparison:
//  - MuJoCo's contacts are soft (a critically damped spring-damper of time constant 0.02 s) where
//    Bullet's are rigid: a landing body sinks into the ground, here up to `sink`, the deepest
//    penetration MuJoCo reports so far (checked below against the bound v tau for the fastest
//    possible landing). The torso can sit lower by that much; a sink under one end tilts it by up
//    to sink / L, L the shoulder–hip distance.
//  - Their friction differs (Bullet: impulses along the sliding direction, 10 solver iterations;
//    MuJoCo: a soft elliptic Coulomb cone). We accept the difference that a +-10 % change of the
//    friction coefficient makes in Bullet itself (`envelope`): two friction models that agree to
//    within the uncertainty of the coefficient they are given.
//  - A soft contact builds its force up over its time constant tau where a rigid one acts at
//    once, so MuJoCo's response to each landing lags Bullet's by up to tau: we accept what
//    shifting Bullet's own trajectory by up to tau changes (`lag`, largest near the landing,
//    where the pitch turns at ~4 rad/s).
// The sink and friction bounds are running maxima (a difference at time t is bounded by what
// either effect could have produced by then); the lag is local. 1e-9 covers round-off.
TEST(MujocoCat, PassiveDropAgreesWithBullet) {
  const scenarios::ScenarioSpec spec = passive_walk_cat();
  const body::ModelSpec& model = spec.episode.model;
  const body::WorldSpec& world = spec.episode.world;
  const std::vector<Sample> bullet = drop_in_bullet(model, world);
  std::vector<double> sink;
  const std::vector<Sample> mujoco = drop_in_mujoco(model, world, sink);
  body::WorldSpec less = world, more = world;
  less.friction *= 0.9;
  more.friction *= 1.1;
  const std::vector<Sample> bullet_less = drop_in_bullet(model, less);
  const std::vector<Sample> bullet_more = drop_in_bullet(model, more);
  ASSERT_EQ(bullet.size(), mujoco.size());

  // Nothing lands faster than a free fall from the start height: v = sqrt(2 g z0).
  const double z0 = body::standing_torso_height(model) + world.drop_height;
  const double fastest_landing = std::sqrt(2.0 * world.gravity * z0);
  EXPECT_LT(sink.back(), fastest_landing * kContactTimeConstant);
  const double shoulder_to_hip =
      model.legs[body::LF].attachment[0] - model.legs[body::LH].attachment[0];

  // The largest change of Bullet's own trajectory within +-tau of sample i.
  const long lag_samples = std::lround(kContactTimeConstant / kSampleEvery);
  const auto lag = [&](size_t i, double Sample::*field) {
    double most = 0.0;
    for (long s = -lag_samples; s <= lag_samples; ++s) {
      const long j = std::clamp<long>(static_cast<long>(i) + s, 0, bullet.size() - 1);
      most = std::max(most, std::abs(bullet[j].*field - bullet[i].*field));
    }
    return most;
  };
  constexpr double kRoundOff = 1e-9;
  double envelope_height = 0.0, envelope_pitch = 0.0;
  double worst_height = 0.0, worst_pitch = 0.0, height_used = 0.0, pitch_used = 0.0;
  for (size_t i = 0; i < bullet.size(); ++i) {
    for (const std::vector<Sample>* other : {&bullet_less, &bullet_more}) {
      envelope_height = std::max(envelope_height, std::abs((*other)[i].height - bullet[i].height));
      envelope_pitch = std::max(envelope_pitch, std::abs((*other)[i].pitch - bullet[i].pitch));
    }
    const double height_tolerance = sink[i] + envelope_height + lag(i, &Sample::height) + kRoundOff;
    const double pitch_tolerance =
        sink[i] / shoulder_to_hip + envelope_pitch + lag(i, &Sample::pitch) + kRoundOff;
    const double dh = std::abs(mujoco[i].height - bullet[i].height);
    const double dp = std::abs(mujoco[i].pitch - bullet[i].pitch);
    const double t = (i + 1) * kSampleEvery;
    EXPECT_LE(dh, height_tolerance) << "t = " << t;
    EXPECT_LE(dp, pitch_tolerance) << "t = " << t;
    worst_height = std::max(worst_height, dh);
    worst_pitch = std::max(worst_pitch, dp);
    height_used = std::max(height_used, dh / height_tolerance);
    pitch_used = std::max(pitch_used, dp / pitch_tolerance);
  }
  std::printf(
      "bullet vs mujoco over %.1f s: height differs by up to %.1f mm (MuJoCo sank %.1f mm; "
      "friction "
      "+-10%% moves Bullet's by %.1f mm), pitch by up to %.3f rad (friction +-10%%: %.3f rad); "
      "at most %.0f %% and %.0f %% of the tolerances\n",
      kDuration, 1e3 * worst_height, 1e3 * sink.back(), 1e3 * envelope_height, worst_pitch,
      envelope_pitch, 100 * height_used, 100 * pitch_used);
  std::printf("final height bullet %.4f mujoco %.4f m, pitch bullet %.3f mujoco %.3f rad\n",
              bullet.back().height, mujoco.back().height, bullet.back().pitch, mujoco.back().pitch);
}

// Torso height, pitch and roll and the 12 joint angles of a cat in the air, every 10 ms.
struct FlightSample {
  std::array<double, 3 + body::kNumJoints> values;
};

// A fixed pattern of joint torques (N m), small enough that no joint reaches its limit in
// kFlight: every hinge, in both engines, moves under the same smooth dynamics.
constexpr double kFlight = 0.3;  // s; the 1 m drop reaches the ground after ~0.45 s
std::array<double, body::kNumJoints> flight_torques() {
  // The forelimb's distal segments are so light (the paw: 4.0e-6 kg m^2 about the wrist) that
  // 1e-3 N m swings them through their range in 0.1 s: the wrists get none, the elbows little.
  return {0.001,  -0.0002, 0.0,     0.0008,  -0.0002, 0.0,
          -0.003, 0.001,   -0.0003, -0.0025, 0.0008,  0.0002};
}

template <class Cat, class Read>
std::vector<FlightSample> fly(Cat& cat, double timestep, Read read) {
  cat.set_joint_torques(flight_torques());
  std::vector<FlightSample> out;
  const long steps = std::lround(kFlight / timestep);
  const long every = std::lround(kSampleEvery / timestep);
  for (long i = 1; i <= steps; ++i) {
    cat.step();
    if (i % every == 0) out.push_back(read(cat));
  }
  return out;
}

std::vector<FlightSample> fly_in_bullet(const body::ModelSpec& model,
                                        const body::WorldSpec& world) {
  body::CatBody cat(model, world);
  return fly(cat, world.timestep, [](const body::CatBody& c) {
    FlightSample s;
    s.values[0] = c.sensors().torso_position[2];
    s.values[1] = c.sensors().torso_pitch;
    s.values[2] = c.sensors().torso_roll;
    for (int j = 0; j < body::kNumJoints; ++j) s.values[3 + j] = c.sensors().joint_angle[j];
    return s;
  });
}

std::vector<FlightSample> fly_in_mujoco(const body::ModelSpec& model,
                                        const body::WorldSpec& world) {
  const MujocoModel mujoco_model(model, world);
  MujocoCat cat(mujoco_model);
  return fly(cat, world.timestep, [](const MujocoCat& c) {
    FlightSample s;
    s.values[0] = c.torso_position()[2];
    s.values[1] = c.torso_pitch();
    s.values[2] = c.torso_roll();
    for (int j = 0; j < body::kNumJoints; ++j) s.values[3 + j] = c.joint_angles()[j];
    return s;
  });
}

// No contact: the multibody dynamics alone (masses, inertias, frames, hinge axes, the splay, the
// knee–ankle tendon), the part a wrong inertia or axis would show at once: the legs swing under
// the torques and the torso turns against them. Dropped from 1 m so the feet stay clear.
//
// Tolerance: both engines integrate with a first-order (semi-implicit Euler) step, so each one's
// error at dt is, to leading order, twice the change from dt to dt / 2 (Richardson). Two engines
// computing the same continuous motion differ by at most the sum of their two errors; we allow
// twice that for what the leading-order estimate leaves out (the higher-order terms): the
// engines' differences come close to the full sum of the two estimates (about half of this
// tolerance), so there is no room for a tighter bound.
TEST(MujocoCat, AirborneCatMovesAsInBullet) {
  scenarios::ScenarioSpec spec = passive_walk_cat();
  body::WorldSpec world = spec.episode.world;
  world.drop_height = 1.0;
  body::WorldSpec half = world;
  half.timestep = 0.5 * world.timestep;
  const body::ModelSpec& model = spec.episode.model;
  const std::vector<FlightSample> bullet = fly_in_bullet(model, world);
  const std::vector<FlightSample> bullet_half = fly_in_bullet(model, half);
  const std::vector<FlightSample> mujoco = fly_in_mujoco(model, world);
  const std::vector<FlightSample> mujoco_half = fly_in_mujoco(model, half);
  ASSERT_EQ(bullet.size(), mujoco.size());
  const char* names[3] = {"torso height", "torso pitch", "torso roll"};
  double worst_used = 0.0, largest_motion = 0.0;
  for (size_t i = 0; i < bullet.size(); ++i)
    for (size_t v = 0; v < bullet[i].values.size(); ++v) {
      const double error_bullet = 2.0 * std::abs(bullet[i].values[v] - bullet_half[i].values[v]);
      const double error_mujoco = 2.0 * std::abs(mujoco[i].values[v] - mujoco_half[i].values[v]);
      const double tolerance = 2.0 * (error_bullet + error_mujoco) + 1e-9;
      const double difference = std::abs(bullet[i].values[v] - mujoco[i].values[v]);
      EXPECT_LE(difference, tolerance)
          << (v < 3 ? names[v] : ("joint " + std::to_string(v - 3)).c_str())
          << " at t = " << (i + 1) * kSampleEvery;
      worst_used = std::max(worst_used, difference / tolerance);
      if (v >= 3)
        largest_motion =
            std::max(largest_motion, std::abs(bullet[i].values[v] - bullet[0].values[v]));
    }
  std::printf(
      "airborne: joints moved up to %.3f rad; engines differ by at most %.0f %% of the "
      "tolerance\n",
      largest_motion, 100 * worst_used);
}

}  // namespace
}  // namespace felis::mujoco
