// Whole-scenario tests: the committed configs run end to end and do what they promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/neural/phase_analysis.hpp"
#include "scenarios/controller_factory.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(FELIS_SOURCE_DIR) / "configs";

sim::EpisodeResult run(const std::string& file, const std::vector<std::string>& overrides = {}) {
  const scenarios::ScenarioSpec spec = scenarios::load_scenario(kConfigs / file, overrides);
  std::unique_ptr<sim::Controller> controller = scenarios::make_controller(spec);
  return sim::run_episode(spec.episode, *controller);
}

// The standing criteria: 5 s up, all four feet in stance carrying the weight, torso height
// within 15 % of the reference.
void expect_standing(const sim::EpisodeResult& r) {
  const sim::Summary& s = r.summary;
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.t_stop;
  EXPECT_NEAR(s.torso_height_mean, s.reference_height, 0.15 * s.reference_height);
  double grf = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(s.stance_fraction_end[leg], 1.0) << leg;
    grf += s.grf_mean[leg];
  }
  EXPECT_NEAR(grf, s.mass * 9.81, 0.05 * s.mass * 9.81);  // time-averaged, so with sway
}

TEST(Scenario, StandOnPostureHarness) { expect_standing(run("stand.yaml")); }

TEST(Scenario, StandOnMusclesAlone) {
  const sim::EpisodeResult r = run("stand_muscles.yaml");
  expect_standing(r);
  // The torques are the muscles' (no joint motor): some muscle carries real force.
  const sim::Recording& rec = r.recording;
  EXPECT_GT(rec.at(rec.rows() - 1, rec.column("LH_VA_force")), 10.0);
  EXPECT_GT(rec.at(rec.rows() - 1, rec.column("LF_EE_force")), 5.0);
}

// The paper's stance laws plus the support feedback (docs/model.md) hold the cat up for 20 s, on
// its muscles; the printed laws alone (paper.yaml) fall within 1 s in the same scenario.
TEST(Scenario, StandOnReflexLawsWithSupportFeedback) {
  const sim::EpisodeResult r = run("stand_reflex.yaml", {"duration=20"});
  expect_standing(r);
  const sim::Recording& rec = r.recording;
  EXPECT_GT(rec.at(rec.rows() - 1, rec.column("LH_VA_force")), 10.0);
  EXPECT_GT(rec.at(rec.rows() - 1, rec.column("LF_EE_force")), 5.0);
  const std::string paper = (kConfigs / "params" / "paper.yaml").string();
  const sim::EpisodeResult printed = run("stand_reflex.yaml", {"controller.params=" + paper});
  EXPECT_TRUE(printed.summary.fell);
  EXPECT_LT(printed.summary.t_stop, 2.0);
}

struct RhythmStats {
  double period = 0.0;
  std::array<neural::PhaseOffsetStatistics, 4> offset;  // relative to LH
};

RhythmStats rhythm(const sim::Recording& rec, double from) {
  const std::vector<double> t = rec.series("t");
  std::array<std::vector<double>, 4> events;
  for (int leg = 0; leg < 4; ++leg)
    events[leg] =
        neural::upward_crossing_times(t, rec.series(std::string(body::kLegNames[leg]) + "_rg"));
  RhythmStats s;
  s.period = neural::mean_period(events[body::LH], from);
  for (int leg = 0; leg < 4; ++leg)
    s.offset[leg] = neural::phase_offset(events[body::LH], events[leg], from);
  return s;
}

double scenario_period(const std::string& file) {
  return scenarios::load_scenario(kConfigs / file).controller.cpg.period;
}

// The RG network runs whatever the body does, so these tests look at the neural outputs alone.
TEST(Scenario, WalkAndTrotRhythmsHoldTheirFootfallOffsets) {
  const std::vector<std::string> longer{"duration=6"};
  const RhythmStats walk = rhythm(run("walk.yaml", longer).recording, 2.0);
  // Lateral-sequence walk: LF 0.25, RH 0.5, RF 0.75 cycles after LH (within 0.1).
  EXPECT_NEAR(walk.offset[body::LF].mean, 0.25, 0.1);
  EXPECT_NEAR(walk.offset[body::RH].mean, 0.5, 0.1);
  EXPECT_NEAR(walk.offset[body::RF].mean, 0.75, 0.1);
  const RhythmStats trot = rhythm(run("trot.yaml", longer).recording, 2.0);
  // Trot: RF with LH (0, i.e. near 0 or 1 on the circle), LF and RH at 0.5.
  EXPECT_LT(std::min(trot.offset[body::RF].mean, 1.0 - trot.offset[body::RF].mean), 0.1);
  EXPECT_NEAR(trot.offset[body::LF].mean, 0.5, 0.1);
  EXPECT_NEAR(trot.offset[body::RH].mean, 0.5, 0.1);
  // Each RG settles at the period its scenario asks for.
  const RhythmStats slow = rhythm(run("slow.yaml", longer).recording, 2.0);
  EXPECT_NEAR(walk.period, scenario_period("walk.yaml"), 0.05);
  EXPECT_NEAR(slow.period, scenario_period("slow.yaml"), 0.05);
  EXPECT_NEAR(trot.period, scenario_period("trot.yaml"), 0.05);
}

// Issue #6's done-when, on the committed gait files (params/optimized.yaml): each runs 20 s
// without falling and moves forward; the steady speeds after 2 s are ordered slow < walk < trot
// with at least 15 % between neighbours; the footfall phases from the stance columns match the
// pattern within 0.12 cycle (walk: LF 0.25, RH 0.5, RF 0.75 after LH; trot: RF 0, LF and RH 0.5).
TEST(Scenario, TheCatWalksAtThreeSpeedsOnOneParameterSet) {
  const std::vector<std::string> twenty{"duration=20", "measure_from=2"};
  struct Gait {
    std::string file;
    std::array<double, 4> target;  // LF RF LH RH after LH
    double speed = 0.0;
  };
  std::array<Gait, 3> gaits{Gait{"slow.yaml", {0.25, 0.75, 0.0, 0.5}},
                            Gait{"walk.yaml", {0.25, 0.75, 0.0, 0.5}},
                            Gait{"trot.yaml", {0.5, 0.0, 0.0, 0.5}}};
  for (Gait& g : gaits) {
    const sim::Summary s = run(g.file, twenty).summary;
    EXPECT_FALSE(s.fell) << g.file << ": " << s.fall_reason << " at " << s.t_stop;
    EXPECT_GT(s.distance, 0.0) << g.file;
    EXPECT_GT(s.steady_speed, 0.0) << g.file;
    EXPECT_GE(s.gait.strides, 10) << g.file;
    for (int leg : {body::LF, body::RF, body::RH})
      EXPECT_LE(std::abs(neural::phase_difference(s.gait.phase_offset[leg], g.target[leg])), 0.12)
          << g.file << " leg " << body::kLegNames[leg] << " at " << s.gait.phase_offset[leg];
    g.speed = s.steady_speed;
  }
  EXPECT_GE(gaits[1].speed, 1.15 * gaits[0].speed) << "walk vs slow";
  EXPECT_GE(gaits[2].speed, 1.15 * gaits[1].speed) << "trot vs walk";
}

// Issue #17's robustness, as a test that does not hang on one chaotic trajectory: each gait runs
// 20 s from five start conditions (dropped from 2, 5, 10 and 15 mm, and from 5 mm with a 0.1 m/s
// sideways push) and must survive at least 4 of the 5. A fall is the episode's own criterion
// (tilt or body contact, docs/configuration.md), so the pass mark is a count, not a trajectory.
TEST(Scenario, EachGaitSurvivesFourOfFiveStartConditions) {
  struct Start {
    const char* drop_height;
    const char* velocity;
  };
  const std::array<Start, 5> starts{Start{"0.002", "[0,0,0]"}, Start{"0.005", "[0,0,0]"},
                                    Start{"0.010", "[0,0,0]"}, Start{"0.015", "[0,0,0]"},
                                    Start{"0.005", "[0,0.1,0]"}};
  for (const char* gait : {"walk.yaml", "slow.yaml", "trot.yaml"}) {
    int survived = 0;
    std::string falls;
    for (const Start& start : starts) {
      const sim::Summary s =
          run(gait, {"duration=20", std::string("start.drop_height=") + start.drop_height,
                     std::string("start.velocity=") + start.velocity})
              .summary;
      if (!s.fell)
        ++survived;
      else
        falls += std::string(" [drop ") + start.drop_height + ", v " + start.velocity + ": " +
                 s.fall_reason + " at " + std::to_string(s.t_stop) + " s]";
    }
    EXPECT_GE(survived, 4) << gait << " survived " << survived << " of 5;" << falls;
  }
}

// The contact solver of the gait files is converged (docs/performance.md, "Solver iterations"):
// the trot run with 4 x the file's solver iterations gives the same gait. The gait is chaotic, so
// single runs are not compared: each setting runs from four drop heights, and the medians over
// them must agree: the hind feet's clearance (the mean of the two) within 2 mm, every leg's duty
// factor within 0.03, the steady speed within 3 %. At 10 iterations the trot of 2026-12-21 (stage
// 30) lifted its hind feet 10.2-10.6 mm against 4.8-5.0 mm at 40 or 80, the error this catches;
// 20 against 80 the medians differ by under 1 mm, 0.01 and 1 %. The pair's mean, not each foot:
// in stage 47's trot one hind foot clears 76-77 mm and the other 78-79, and which one is set by
// the start (at 80 iterations the higher is LH from the 2 mm drop, RH from the others), so each
// foot's median moves by 2 mm between settings while the pair's moves by 0.5.
// A start that falls at one setting and not at the other fails the test: the solver decided the
// fall. A start that falls at both is a fact about that start, not about the solver (stage 49's
// trot falls from the 2 mm drop at 1.75 s with 20 and with 80 iterations, and survives 1, 3, 4,
// 5, 7, 10, 15 and 20 mm; EachGaitSurvivesFourOfFiveStartConditions is the robustness test):
// it is left out of both medians, and at least 3 of the 4 starts must walk at both settings.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct TrotMedians {
  double speed = 0.0;
  std::array<double, 4> duty{};
  double hind_clearance = 0.0;  // median over the starts of the two hind feet's mean
};

TrotMedians trot_medians(const std::vector<sim::Summary>& runs) {
  std::vector<double> speed;
  std::vector<double> hind_clearance;
  std::array<std::vector<double>, 4> duty;
  for (const sim::Summary& s : runs) {
    speed.push_back(s.steady_speed);
    for (int leg = 0; leg < 4; ++leg) duty[leg].push_back(s.gait.duty_factor[leg]);
    hind_clearance.push_back(0.5 * (s.foot_clearance[body::LH] + s.foot_clearance[body::RH]));
  }
  TrotMedians m;
  m.speed = median(speed);
  for (int leg = 0; leg < 4; ++leg) m.duty[leg] = median(duty[leg]);
  m.hind_clearance = median(hind_clearance);
  return m;
}

// "walks", or how and when the run fell.
std::string outcome(const sim::Summary& s) {
  return s.fell ? s.fall_reason + " at " + std::to_string(s.t_stop) : "walks";
}

TEST(Scenario, TheTrotsContactSolverIsConverged) {
  const int iterations =
      scenarios::load_scenario(kConfigs / "trot.yaml").episode.world.solver_iterations;
  const std::string more = "physics.solver_iterations=" + std::to_string(4 * iterations);
  std::vector<sim::Summary> file_runs, converged_runs;
  std::string fell_from;
  for (const char* drop : {"0.002", "0.005", "0.010", "0.015"}) {
    const std::vector<std::string> start{"duration=20", "measure_from=2",
                                         std::string("start.drop_height=") + drop};
    std::vector<std::string> with_more = start;
    with_more.push_back(more);
    const sim::Summary file = run("trot.yaml", start).summary;
    const sim::Summary converged = run("trot.yaml", with_more).summary;
    EXPECT_EQ(file.fell, converged.fell) << "drop " << drop << ": the solver decides the fall ("
                                         << iterations << " iterations: " << outcome(file) << "; "
                                         << 4 * iterations << ": " << outcome(converged) << ")";
    if (file.fell || converged.fell) {
      fell_from += std::string(" ") + drop;
      continue;
    }
    file_runs.push_back(file);
    converged_runs.push_back(converged);
  }
  ASSERT_GE(file_runs.size(), 3u) << "the trot falls from the drops" << fell_from;
  const TrotMedians file = trot_medians(file_runs);
  const TrotMedians converged = trot_medians(converged_runs);
  const std::string which =
      std::to_string(iterations) + " against " + std::to_string(4 * iterations) + " iterations";
  EXPECT_NEAR(file.speed, converged.speed, 0.03 * converged.speed) << which;
  for (int leg = 0; leg < 4; ++leg)
    EXPECT_NEAR(file.duty[leg], converged.duty[leg], 0.03) << which << ", " << body::kLegNames[leg];
  EXPECT_NEAR(file.hind_clearance, converged.hind_clearance, 0.002) << which << ", hind feet";
}

}  // namespace
}  // namespace felis
