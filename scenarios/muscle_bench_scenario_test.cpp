#include "scenarios/muscle_bench_scenario.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

#include "engine/muscle/curves.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(MuscleBenchScenario, IsometricCaseSettlesAtFmax) {
  const fs::path file = fs::path(FELIS_SOURCE_DIR) / "configs/muscle/isometric.yaml";
  ASSERT_TRUE(is_muscle_bench(file));
  const MuscleBenchSpec spec = load_muscle_bench(file);
  const fs::path out = fs::temp_directory_path() / "felis_bench_iso";
  const muscle::BenchSample last = run_muscle_bench_scenario(spec, out);
  // l_mtu = 0.308 = l_opt + l_slack (1 + 0.04): f_l(1) = 1 and f_se(eps_ref) = 1 -> F = F_max.
  EXPECT_NEAR(last.force, 100.0, 1.5);
  EXPECT_NEAR(last.l_ce, 0.1, 0.002);
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,stim,act,l_mtu,l_ce,v_ce,force");
  EXPECT_TRUE(fs::exists(out / "curves_fl.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.yaml"));
  fs::remove_all(out);
}

TEST(MuscleBenchScenario, SummaryReadsBackAnyNameAndTheExactForce) {
  MuscleBenchSpec spec =
      load_muscle_bench(fs::path(FELIS_SOURCE_DIR) / "configs/muscle/isometric.yaml");
  spec.name = "walk: fast #1";
  spec.curves = false;
  const fs::path out = fs::temp_directory_path() / "felis_bench_name";
  const muscle::BenchSample last = run_muscle_bench_scenario(spec, out);
  const YAML::Node summary = YAML::LoadFile((out / "summary.yaml").string());
  EXPECT_EQ(summary["scenario"].as<std::string>(), "walk: fast #1");
  EXPECT_EQ(summary["kind"].as<std::string>(), "muscle");
  EXPECT_EQ(summary["final_force"].as<double>(), last.force);  // every digit, not %.9g
  fs::remove_all(out);
}

TEST(MuscleBenchScenario, IsometricEquilibriumAtOtherLengthsMatchesTheCurves) {
  // Independent equilibrium: with A = 1 and v = 0, F/F_max = f_l(l) + f_pe(l) = f_se(eps) where
  // l_ce = l * l_opt and l_mtu = l_ce + l_slack (1 + eps); solve for l by bisection on the curves.
  const double l_opt = 0.1, l_slack = 0.2;
  for (double l_mtu : {0.29, 0.30, 0.32, 0.33}) {
    auto mismatch = [&](double l) {
      const double eps = (l_mtu - l * l_opt - l_slack) / l_slack;
      const double tendon = eps > 0 ? (eps / 0.04) * (eps / 0.04) : 0.0;
      const double fl = std::exp(std::log(0.05) * std::pow(std::abs((l - 1) / 0.56), 3));
      const double pe = l > 1 ? ((l - 1) / 0.56) * ((l - 1) / 0.56) : 0.0;
      return tendon - (fl + pe);
    };
    double lo = 0.3, hi = 1.9;  // mismatch(lo) > 0 (tendon stretched), mismatch(hi) < 0
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mismatch(mid) > 0 ? lo : hi) = mid;
    }
    const double l = 0.5 * (lo + hi);
    const double eps = (l_mtu - l * l_opt - l_slack) / l_slack;
    const double expected = 100.0 * (eps / 0.04) * (eps / 0.04);

    const fs::path file = fs::temp_directory_path() / "felis_bench_len.yaml";
    std::ofstream(file) << "kind: muscle\nname: len\nduration: 1.5\ntimestep: 0.0005\n"
                        << "muscle: {f_max: 100, l_opt: 0.1, l_slack: 0.2, v_max: 12}\n"
                        << "protocol: {type: isometric, l_mtu: " << l_mtu
                        << ", stimulation: 1.0}\n";
    const fs::path out = fs::temp_directory_path() / "felis_bench_len";
    const muscle::BenchSample last = run_muscle_bench_scenario(load_muscle_bench(file), out);
    EXPECT_NEAR(last.force, expected, 0.015 * expected) << "l_mtu " << l_mtu;
    fs::remove_all(out);
    fs::remove(file);
  }
}

}  // namespace
}  // namespace felis::scenarios
