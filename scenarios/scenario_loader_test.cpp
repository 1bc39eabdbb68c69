#include "scenarios/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "scenarios/config/config_error.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

// Writes a scenario next to a copy-free reference to the real cat model.
class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("felis_scenario_test_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string model_path() const {
    return (fs::path(FELIS_SOURCE_DIR) / "configs/models/cat.yaml").string();
  }
  // Line 1: name, 2: model, 3: duration, 4: controller.
  std::string scenario(const std::string& duration_line) const {
    return "name: t\nmodel: " + model_path() + "\n" + duration_line +
           "\ncontroller: {type: posture}\n";
  }
  // Expects load_scenario to throw naming this line and column.
  void expect_error(const fs::path& file, int line, int column, const std::string& fragment,
                    const std::vector<std::string>& overrides = {}) {
    try {
      load_scenario(file, overrides);
      FAIL() << "no error for " << file;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.line, line) << e.what();
      EXPECT_EQ(e.column, column) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
          << e.what();
    }
  }
  fs::path dir_;
};

TEST_F(ScenarioFiles, ValidScenarioReadsWithDefaults) {
  const ScenarioSpec s = load_scenario(write("ok.yaml", scenario("duration: 2.5")));
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.episode.duration, 2.5);
  EXPECT_DOUBLE_EQ(s.episode.world.timestep, 0.001);
  EXPECT_EQ(s.episode.record_every, 5);
  EXPECT_EQ(s.controller.type, "posture");
}

TEST_F(ScenarioFiles, MisspeltKeyNamesItsLine) {
  expect_error(write("typo.yaml", scenario("duratoin: 2")), 3, 1, "duration");
}

TEST_F(ScenarioFiles, NegativeDuration) {
  expect_error(write("neg.yaml", scenario("duration: -1")), 3, 11, "duration > 0");
}

TEST_F(ScenarioFiles, NanDuration) {
  expect_error(write("nan.yaml", scenario("duration: .nan")), 3, 11, "finite");
}

TEST_F(ScenarioFiles, WrongType) {
  expect_error(write("type.yaml", scenario("duration: long")), 3, 11, "number");
}

TEST_F(ScenarioFiles, SyntaxError) {
  // The unclosed '[' opens at line 3, column 11.
  expect_error(write("syntax.yaml", scenario("duration: [1, 2")), 3, 11, "");
}

TEST_F(ScenarioFiles, MissingModelFile) {
  expect_error(write("missing.yaml", "name: t\nmodel: nowhere.yaml\ncontroller: {type: none}\n"), 2,
               8, "not found");
}

TEST_F(ScenarioFiles, RelativeModelPathResolvesAgainstTheScenario) {
  std::ifstream in(model_path());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write("cat.yaml", text);
  const ScenarioSpec s =
      load_scenario(write("rel.yaml", "name: r\nmodel: cat.yaml\ncontroller: {type: none}\n"));
  EXPECT_EQ(s.model_file, dir_ / "cat.yaml");
}

TEST_F(ScenarioFiles, ZeroMassInTheModelNamesTheModelLine) {
  std::ifstream in(model_path());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "thigh: {length: 0.1042, radius: 0.019, mass: 0.125}";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "thigh: {length: 0.1042, radius: 0.019, mass: 0}");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::size_t line_start = text.rfind('\n', at) + 1;
  const int column = 1 + static_cast<int>(text.find("mass: 0}", at) + 6 - line_start);
  write("cat.yaml", text);
  const fs::path s = write("zero.yaml", "name: z\nmodel: cat.yaml\ncontroller: {type: none}\n");
  try {
    load_scenario(s);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file, (dir_ / "cat.yaml").string()) << e.what();
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_EQ(e.column, column) << e.what();
    EXPECT_NE(std::string(e.what()).find("mass > 0"), std::string::npos) << e.what();
  }
}

TEST_F(ScenarioFiles, SetOverridesAScalar) {
  const fs::path f = write("set.yaml", scenario("duration: 2\nterrain: {friction: 0.9}"));
  const ScenarioSpec s = load_scenario(f, {"duration=7", "terrain.friction=0.6"});
  EXPECT_DOUBLE_EQ(s.episode.duration, 7.0);
  EXPECT_DOUBLE_EQ(s.episode.world.friction, 0.6);
}

TEST_F(ScenarioFiles, FitnessOptionsAreRead) {
  const ScenarioSpec s = load_scenario(write(
      "fit.yaml", scenario("duration: 2\nfitness: {fall_gain: 2000, distance_rule: printed}")));
  EXPECT_DOUBLE_EQ(s.episode.fitness.fall_gain, 2000.0);
  EXPECT_EQ(s.episode.fitness.distance_rule, sim::DistancePenaltyRule::printed);
  // Not given: the paper's values.
  EXPECT_DOUBLE_EQ(s.episode.fitness.distance_penalty_gain, 2.0e4);
}

// A reflex scenario's footfall target is its CPG pattern's phases; phase_gain defaults to 0 (the
// paper's F1).
TEST_F(ScenarioFiles, PhaseTargetComesFromTheCpgPattern) {
  const std::string params = (fs::path(FELIS_SOURCE_DIR) / "configs/params/paper.yaml").string();
  const std::string reflex = "name: t\nmodel: " + model_path() +
                             "\nduration: 2\ncontroller:\n  type: reflex\n  params: " + params +
                             "\n  cpg: {gait: trot, period: 0.6}\n";
  const ScenarioSpec plain = load_scenario(write("trot.yaml", reflex));
  EXPECT_TRUE(plain.episode.has_target_phase);
  EXPECT_DOUBLE_EQ(plain.episode.fitness.phase_gain, 0.0);
  // Trot: LF and RH half a cycle after LH, RF with it.
  EXPECT_DOUBLE_EQ(plain.episode.target_phase[0], 0.5);
  EXPECT_DOUBLE_EQ(plain.episode.target_phase[1], 0.0);
  EXPECT_DOUBLE_EQ(plain.episode.target_phase[3], 0.5);
  const ScenarioSpec gained =
      load_scenario(write("trot_gain.yaml", reflex + "fitness: {phase_gain: 300}\n"));
  EXPECT_DOUBLE_EQ(gained.episode.fitness.phase_gain, 300.0);
  expect_error(write("trot_neg.yaml", reflex + "fitness: {phase_gain: -1}\n"), 8, 23, "phase_gain");
  // A posture controller has no pattern.
  EXPECT_FALSE(load_scenario(write("p.yaml", scenario("duration: 2"))).episode.has_target_phase);
}

// controller.cpg.stance_fraction: absent = the symmetric RG (no bias at all); a fraction sets a
// positive extensor bias (a longer extensor phase); one the RG cannot reach is an error at its
// value.
TEST_F(ScenarioFiles, StanceFractionSetsTheExtensorBias) {
  const std::string params = (fs::path(FELIS_SOURCE_DIR) / "configs/params/paper.yaml").string();
  const std::string head = "name: t\nmodel: " + model_path() +
                           "\nduration: 2\ncontroller:\n  type: reflex\n  params: " + params +
                           "\n  cpg: {gait: trot, period: 0.6";
  const ScenarioSpec plain = load_scenario(write("sym.yaml", head + "}\n"));
  EXPECT_EQ(plain.controller.reflex.rhythm.extensor_bias, 0.0);
  const ScenarioSpec shaped =
      load_scenario(write("long.yaml", head + ", stance_fraction: 0.58}\n"));
  EXPECT_GT(shaped.controller.reflex.rhythm.extensor_bias, 0.0);
  EXPECT_LT(shaped.controller.reflex.rhythm.extensor_bias, 1.0);
  expect_error(write("far.yaml", head + ", stance_fraction: 0.99}\n"), 7, 51,
               "extensor-phase fraction of 0.99");
  expect_error(write("one.yaml", head + ", stance_fraction: 1}\n"), 7, 51, "expected");
}

TEST_F(ScenarioFiles, StartVelocityIsReadAndBounded) {
  const ScenarioSpec s =
      load_scenario(write("push.yaml", scenario("duration: 2\nstart: {velocity: [0, 0.1, 0]}")));
  EXPECT_DOUBLE_EQ(s.episode.world.start_velocity[1], 0.1);
  EXPECT_DOUBLE_EQ(
      load_scenario(write("still.yaml", scenario("duration: 2"))).episode.world.start_velocity[0],
      0.0);
  expect_error(write("fast.yaml", scenario("duration: 2\nstart: {velocity: [9, 0, 0]}")), 4, 19,
               "within +-5 m/s");
}

// physics: the solver's iteration cap and its early-stop threshold reach the world; defaults 10
// and 0 (Bullet's own: never stop early); a negative threshold is an error at its value.
TEST_F(ScenarioFiles, SolverSettingsAreReadAndBounded) {
  const ScenarioSpec d = load_scenario(write("default.yaml", scenario("duration: 2")));
  EXPECT_EQ(d.episode.world.solver_iterations, 10);
  EXPECT_EQ(d.episode.world.solver_residual_threshold, 0.0);
  const ScenarioSpec s = load_scenario(write(
      "solver.yaml",
      scenario("duration: 2\nphysics: {solver_iterations: 20, solver_residual_threshold: 1e-6}")));
  EXPECT_EQ(s.episode.world.solver_iterations, 20);
  EXPECT_DOUBLE_EQ(s.episode.world.solver_residual_threshold, 1e-6);
  expect_error(
      write("negative.yaml", scenario("duration: 2\nphysics: {solver_residual_threshold: -1}")), 4,
      38, "solver_residual_threshold >= 0");
}

TEST_F(ScenarioFiles, SetOfAMisspeltKeyIsRejected) {
  const fs::path f = write("settypo.yaml", scenario("duration: 2"));
  EXPECT_THROW(load_scenario(f, {"duraton=7"}), config::ConfigError);
}

TEST_F(ScenarioFiles, SetWithBadValueIsCheckedLikeTheFile) {
  const fs::path f = write("setbad.yaml", scenario("duration: 2"));
  EXPECT_THROW(load_scenario(f, {"duration=-3"}), config::ConfigError);
}

// `--set model.<path>=value` edits the model file the scenario names, through its `base:` chain.
TEST_F(ScenarioFiles, SetReachesIntoTheModelTheScenarioNames) {
  write("base.yaml", "base: " + model_path() + "\nname: b\ntorso: {mass: 2.0}\n");
  const fs::path f = write("m.yaml", "name: t\nmodel: base.yaml\ncontroller: {type: posture}\n");
  const ScenarioSpec plain = load_scenario(f);
  EXPECT_DOUBLE_EQ(plain.episode.model.torso.mass, 2.0);
  const ScenarioSpec heavy = load_scenario(f, {"model.torso.mass=4.4", "duration=3"});
  EXPECT_DOUBLE_EQ(heavy.episode.model.torso.mass, 4.4);
  EXPECT_DOUBLE_EQ(heavy.episode.duration, 3.0);
  // A value only the base file (cat.yaml) writes: the thigh's mass is 0.125 kg there.
  const ScenarioSpec thigh = load_scenario(f, {"model.legs.hindlimb.segments.thigh.mass=0.2"});
  EXPECT_DOUBLE_EQ(thigh.episode.model.legs[body::LH].segments[0].mass, 0.2);
  EXPECT_DOUBLE_EQ(plain.episode.model.legs[body::LH].segments[0].mass, 0.125);
  // `model=` still names another file, and a model key may follow it.
  const ScenarioSpec other = load_scenario(f, {"model=" + model_path(), "model.torso.mass=5"});
  EXPECT_DOUBLE_EQ(other.episode.model.torso.mass, 5.0);
}

// A bad value given with --set model.<path> is reported where the value it replaces is written:
// here in cat.yaml (the base of the scenario's model), at the torso's `mass` value.
TEST_F(ScenarioFiles, BadModelSetIsReportedInTheFileThatWritesTheValue) {
  std::ifstream in(model_path());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t torso = text.find("\ntorso:");
  const std::size_t mass = text.find("  mass: ", torso);
  ASSERT_NE(mass, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + mass, '\n'));
  write("base.yaml", "base: " + model_path() + "\nname: b\n");
  const fs::path f = write("m.yaml", "name: t\nmodel: base.yaml\ncontroller: {type: posture}\n");
  try {
    load_scenario(f, {"model.torso.mass=-1"});
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file, model_path()) << e.what();
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_EQ(e.column, 9) << e.what();  // "  mass: " is 8 characters
    EXPECT_NE(e.message.find("(from --set model.torso.mass=-1)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario(f, {"model.torso.mas=1"}), config::ConfigError);
}

}  // namespace
}  // namespace felis::scenarios
