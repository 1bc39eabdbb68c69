#include "scenarios/figures_command.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "scenarios/figures_metrics.hpp"
#include "scenarios/pareto_record.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("felis_figures_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_generation(const fs::path& run_dir, int generation, const std::string& rows) {
  fs::create_directories(run_dir / "generations");
  char name[32];
  std::snprintf(name, sizeof name, "gen_%04d.csv", generation);
  std::ofstream(run_dir / "generations" / name) << "G_a,F1,F2,rank\n" << rows;
}

bool contains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(ParetoFront, KeepsOnlyNonDominatedPointsAndEveryTie) {
  // (3, 4) is dominated by (2, 3); (2, 4) by (2, 3) too (equal F1, worse F2); (5, 1) and (6, 1)
  // by (4, 1) (equal F2, worse F1). The two equal (2, 3) do not dominate each other: both stay,
  // as in the optimiser's ranks (optimize::nondominated_ranks gives both rank 0).
  const std::vector<Objectives> front =
      pareto_front({{3, 4}, {1, 5}, {2, 3}, {5, 1}, {4, 1}, {2, 3}, {2, 4}, {6, 1}});
  const std::vector<std::pair<double, double>> expected = {{1, 5}, {2, 3}, {2, 3}, {4, 1}};
  ASSERT_EQ(front.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(front[i].F1, expected[i].first) << i;
    EXPECT_EQ(front[i].F2, expected[i].second) << i;
  }
}

TEST(EvenlySpacedIndices, FirstAndLastIncluded) {
  // i * 199 / 4 = 0, 49.75, 99.5, 149.25, 199, rounded to the nearest.
  EXPECT_EQ(evenly_spaced_indices(200, 5), (std::vector<std::size_t>{0, 50, 100, 149, 199}));
  EXPECT_EQ(evenly_spaced_indices(3, 5), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(evenly_spaced_indices(7, 1), (std::vector<std::size_t>{6}));
  EXPECT_TRUE(evenly_spaced_indices(0, 5).empty());
}

TEST(FindOptimizationRecord, TakesTheRunWithMostGenerations) {
  const fs::path dir = scratch_dir("record");
  write_generation(dir / "a", 1, "0,1,1,0\n");
  write_generation(dir / "a", 2, "0,1,1,0\n");
  write_generation(dir / "b", 10, "0,1,1,0\n");
  write_generation(dir / "b", 2, "0,1,1,0\n");
  write_generation(dir / "b", 7, "0,1,1,0\n");
  const auto record = find_optimization_record(dir);
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->run_dir.filename(), "b");
  ASSERT_EQ(record->generations.size(), 3u);
  EXPECT_EQ(record->generations[0].generation, 2);
  EXPECT_EQ(record->generations[1].generation, 7);
  EXPECT_EQ(record->generations[2].generation, 10);
  // A run folder itself works too.
  EXPECT_EQ(find_optimization_record(dir / "a")->generations.size(), 2u);
}

TEST(FindOptimizationRecord, SaysWhatIsMissing) {
  std::string why;
  EXPECT_FALSE(find_optimization_record(scratch_dir("empty_record"), &why).has_value());
  EXPECT_NE(why.find("no optimisation record"), std::string::npos) << why;
  EXPECT_NE(why.find("gen_NNNN.csv"), std::string::npos) << why;
}

TEST(ReadObjectives, NamesTheMissingColumn) {
  const fs::path dir = scratch_dir("objectives");
  std::ofstream(dir / "g.csv") << "F1,rank\n1,0\n";
  try {
    read_objectives(dir / "g.csv");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'F2'"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "h.csv") << "x, F2 , F1\n9, 2.5, 1.5\n9,4,3\n";
  const std::vector<Objectives> points = read_objectives(dir / "h.csv");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].F1, 1.5);
  EXPECT_EQ(points[0].F2, 2.5);
}

TEST(CompareMetrics, NumbersWithinToleranceOthersExactly) {
  const std::map<std::string, std::string> committed = {{"gaits.walk.mean_speed", "0.5"},
                                                        {"gaits.walk.fell", "false"},
                                                        {"gaits.walk.t_stop", "5"},
                                                        {"gone", "1"},
                                                        {"check_tolerance.relative", "0.02"}};
  std::map<std::string, std::string> fresh = {{"gaits.walk.mean_speed", "0.5105"},
                                              {"gaits.walk.fell", "false"},
                                              {"gaits.walk.t_stop", "5"},
                                              {"gone", "1"}};
  const MetricTolerance tolerance{0.02, 0.001};
  // allowed = 0.001 + 0.02 * 0.5 = 0.011 >= 0.0105
  EXPECT_TRUE(compare_metrics(committed, fresh, tolerance).empty());
  fresh["gaits.walk.mean_speed"] = "0.512";  // 0.012 > 0.011
  fresh["gaits.walk.fell"] = "true";
  fresh.erase("gone");
  fresh["added"] = "3";
  const std::vector<std::string> drift = compare_metrics(committed, fresh, tolerance);
  EXPECT_EQ(drift.size(), 4u);
  EXPECT_TRUE(contains(drift, "gaits.walk.mean_speed: committed 0.5, now 0.512"));
  EXPECT_TRUE(contains(drift, "gaits.walk.fell: committed 'false', now 'true'"));
  EXPECT_TRUE(contains(drift, "gone: in the committed metrics"));
  EXPECT_TRUE(contains(drift, "added: new"));
}

TEST(StoredTolerance, ReadFromTheCommittedFile) {
  const MetricTolerance t =
      stored_tolerance({{"check_tolerance.relative", "0.1"}}, MetricTolerance{0.02, 0.005});
  EXPECT_EQ(t.relative, 0.1);
  EXPECT_EQ(t.absolute, 0.005);
}

TEST(FlattenYaml, DottedPathsAndSequenceIndices) {
  const fs::path dir = scratch_dir("flatten");
  std::ofstream(dir / "m.yaml") << "a:\n  b: 1\n  c: [2, 3]\nd: x\n";
  const auto flat = flatten_yaml_file(dir / "m.yaml");
  EXPECT_EQ(flat, (std::map<std::string, std::string>{
                      {"a.b", "1"}, {"a.c.0", "2"}, {"a.c.1", "3"}, {"d", "x"}}));
}

TEST(MakeFigures, FromAShortRunAndASmallRecord) {
  const fs::path dir = scratch_dir("make");
  // Generation 1: front (1, 4), (2, 2); (3, 3) dominated. Generation 2: front (0.5, 3), (1, 1).
  write_generation(dir / "record/paper", 1, "0,1,4,0\n0,2,2,0\n0,3,3,1\n");
  write_generation(dir / "record/paper", 2, "0,1,1,0\n0,0.5,3,0\n0,2,2,1\n");
  FiguresOptions options;
  options.out_dir = dir / "figures";
  options.scenarios = {fs::path(FELIS_SOURCE_DIR) / "configs/stand.yaml"};
  options.overrides = {"duration=0.4", "output.width=160", "output.height=120",
                       "output.snapshot_count=3"};
  options.optimization = dir / "record";
  options.video = false;
  options.skip_missing = true;
  options.progress = false;
  // A front of an earlier record's generation 99 must not stay beside this record's.
  fs::create_directories(options.out_dir / "data");
  std::ofstream(options.out_dir / "data/pareto_gen_0099.csv") << "F1,F2\n1,1\n";
  const FiguresReport report = make_figures(options);
  EXPECT_TRUE(report.failed.empty()) << report.failed.front();
  EXPECT_FALSE(fs::exists(options.out_dir / "data/pareto_gen_0099.csv"));
  for (const char* figure : {"fig4_pareto.png", "fig6_snapshots.png", "fig7_torso.png",
                             "fig8_torque.png", "metrics.yaml", "fig4_pareto.gp", "fig7_torso.gp",
                             "data/stand.csv", "data/pareto_gen_0002.csv"})
    EXPECT_TRUE(fs::exists(options.out_dir / figure)) << figure;
  // The posture harness has no pattern formation: fig5 is skipped, saying why.
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_NE(report.skipped[0].find("fig5_pf_input.png: no column 'LF_pf1'"), std::string::npos)
      << report.skipped[0];

  const auto metrics = flatten_yaml_file(options.out_dir / "metrics.yaml");
  EXPECT_EQ(metrics.at("figures.fig4_pareto.png"), "made");
  EXPECT_EQ(metrics.at("figures.fig5_pf_input.png"), "not made");
  EXPECT_EQ(metrics.at("gaits.stand.fell"), "false");
  EXPECT_EQ(std::stod(metrics.at("gaits.stand.duration")), 0.4);
  EXPECT_EQ(metrics.at("optimization.generations.1.front_size"), "2");
  EXPECT_EQ(metrics.at("optimization.generations.2.front_size"), "2");
  EXPECT_EQ(std::stod(metrics.at("optimization.generations.2.F1_min")), 0.5);
  EXPECT_EQ(std::stod(metrics.at("optimization.generations.2.F2_min")), 1.0);
  EXPECT_EQ(std::stod(metrics.at("check_tolerance.relative")), 0.02);

  // A committed file that differs in one number is drift; an identical one is not.
  std::ifstream in(options.out_dir / "metrics.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "same.yaml") << text;
  const std::string key = "    front_size: 2, F1_min: 0.5";
  const std::size_t at = text.find("F1_min: 0.5");
  ASSERT_NE(at, std::string::npos) << key;
  text.replace(at, std::string("F1_min: 0.5").size(), "F1_min: 0.7");
  std::ofstream(dir / "changed.yaml") << text;
  const auto fresh = flatten_yaml_file(options.out_dir / "metrics.yaml");
  EXPECT_TRUE(compare_metrics(flatten_yaml_file(dir / "same.yaml"), fresh, {}).empty());
  const auto drift = compare_metrics(flatten_yaml_file(dir / "changed.yaml"), fresh, {});
  ASSERT_EQ(drift.size(), 1u);
  EXPECT_NE(drift[0].find("optimization.generations.2.F1_min"), std::string::npos) << drift[0];
}

TEST(MakeFigures, MissingInputsFailUnlessSkipped) {
  const fs::path dir = scratch_dir("missing");
  FiguresOptions options;
  options.out_dir = dir / "figures";
  options.scenarios = {dir / "no_such_walk.yaml"};
  options.optimization = dir / "no_record";
  options.progress = false;
  options.check = dir / "no_committed_metrics.yaml";
  const FiguresReport report = make_figures(options);
  EXPECT_FALSE(report.ok());
  EXPECT_TRUE(contains(report.failed, "no_such_walk.yaml: no scenario file"));
  EXPECT_TRUE(contains(report.failed, "fig4_pareto.png: no optimisation record"));
  for (const std::string& figure : figure_names())
    EXPECT_TRUE(contains(report.failed, figure + ":")) << figure;
  EXPECT_TRUE(contains(report.failed, "metrics check: no committed metrics file"));
  EXPECT_TRUE(fs::exists(options.out_dir / "metrics.yaml"));
  EXPECT_TRUE(report.skipped.empty());
}

}  // namespace
}  // namespace felis::scenarios
