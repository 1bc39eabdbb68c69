// Each plot function makes a PNG (checked by reading it back) and a rerunnable script.
#include "render/plots.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "render/png_reader.hpp"
#include "render/subprocess.hpp"

namespace felis::render {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("felis_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const char* kLegs[] = {"LF", "RF", "LH", "RH"};

// A small timeseries with every column the run plots use (50 samples over 1 s).
std::string write_timeseries(const fs::path& dir, bool with_torque = true) {
  fs::create_directories(dir);
  const fs::path path = dir / "timeseries.csv";
  std::ofstream out(path);
  out << "t,torso_vx,torso_ax,torso_az";
  for (const char* leg : kLegs) {
    const bool fore = leg[1] == 'F';
    out << "," << leg << "_stance," << leg << "_pf1," << leg << "_pf2," << leg << "_rg";
    if (with_torque) {
      for (const char* joint : fore ? std::vector<const char*>{"shoulder", "elbow", "wrist"}
                                    : std::vector<const char*>{"hip", "knee", "ankle"}) {
        out << "," << leg << "_" << joint << "_torque";
      }
    }
  }
  out << "\n";
  for (int i = 0; i < 50; ++i) {
    const double t = i * 0.02;
    out << t << "," << 0.3 + 0.05 * std::sin(6 * t) << "," << std::cos(6 * t) << ","
        << 0.5 * std::sin(12 * t);
    for (int leg = 0; leg < 4; ++leg) {
      const double phase = 2 * M_PI * (2 * t + 0.25 * leg);
      out << "," << (std::sin(phase) > -0.3 ? 1 : 0) << "," << std::max(0.0, std::sin(phase)) << ","
          << std::max(0.0, -std::sin(phase)) << "," << std::sin(phase);
      if (with_torque) {
        for (int j = 0; j < 3; ++j) out << "," << 0.2 * std::sin(phase + j);
      }
    }
    out << "\n";
  }
  return path.string();
}

void expect_png(const PlotFiles& files, int min_width) {
  ASSERT_TRUE(fs::exists(files.png)) << files.png;
  ASSERT_TRUE(fs::exists(files.script)) << files.script;
  EXPECT_EQ(fs::path(files.script).extension(), ".gp");
  EXPECT_EQ(fs::path(files.script).parent_path(), fs::path(files.png).parent_path());
  const Image image = read_png(files.png);
  EXPECT_GE(image.width, min_width);
  EXPECT_GE(image.height, 200);
  // A real figure has both white background and dark ink.
  int dark = 0;
  for (int y = 0; y < image.height; y += 2) {
    for (int x = 0; x < image.width; x += 2) dark += image.pixel(x, y)[0] < 80;
  }
  EXPECT_GT(dark, 100);
}

TEST(Plots, TimeseriesFiguresForOneAndThreeRuns) {
  const fs::path dir = scratch_dir("plots");
  const std::vector<PlotRun> one = {{write_timeseries(dir / "walk"), ""}};
  const std::vector<PlotRun> three = {{one[0].csv_path, "walk"},
                                      {write_timeseries(dir / "slow"), "slow walk"},
                                      {write_timeseries(dir / "trot"), "trot"}};
  const fs::path figures = dir / "figures";
  expect_png(plot_torque(one, (figures / "torque.png").string()), 1200);
  expect_png(plot_torque(three, (figures / "torque3.png").string()), 1800);
  expect_png(plot_torso(three, (figures / "torso.png").string()), 1800);
  expect_png(plot_pf(one, (figures / "pf.png").string()), 1200);
  expect_png(plot_gait(three, (figures / "gait.png").string()), 1800);
}

TEST(Plots, ScriptReferencesTheCsvRelativelyAndReruns) {
  const fs::path dir = scratch_dir("plots_rerun");
  const std::string csv = write_timeseries(dir / "walk");
  const PlotFiles files = plot_torso({{csv, "walk"}}, (dir / "figures" / "torso.png").string());
  std::ifstream script(files.script);
  const std::string text((std::istreambuf_iterator<char>(script)), {});
  EXPECT_NE(text.find("'../walk/timeseries.csv'"), std::string::npos);
  fs::remove(files.png);
  const ProcessResult rerun = run_process({"gnuplot", "torso.gp"}, (dir / "figures").string());
  EXPECT_EQ(rerun.exit_status, 0) << rerun.error_output;
  EXPECT_TRUE(fs::exists(files.png));
}

TEST(Plots, MuscleCurvesAndParetoFronts) {
  const fs::path dir = scratch_dir("plots_curves");
  {
    std::ofstream fl(dir / "force_length.csv");
    fl << "l_norm,f_norm,f_passive\n";
    for (int i = 0; i <= 40; ++i) {
      const double l = 0.4 + i * 0.03;
      fl << l << "," << std::exp(std::log(0.05) * std::pow(std::abs((l - 1) / 0.56), 3)) << ","
         << (l > 1 ? std::pow((l - 1) / 0.6, 2) : 0.0) << "\n";
    }
    std::ofstream fv(dir / "force_velocity.csv");
    fv << "v_norm,f_norm\n";
    for (int i = 0; i <= 40; ++i) {
      const double v = -1 + i * 0.05;
      fv << v << "," << (v < 0 ? (1 + v) / (1 - 5 * v) : 1.5 - 0.5 * (1 - v) / (1 + 7.56 * 5 * v))
         << "\n";
    }
  }
  expect_png(plot_muscle_curves({{(dir / "force_length.csv").string(), "MTU"}},
                                {{(dir / "force_velocity.csv").string(), "MTU"}},
                                (dir / "muscle.png").string()),
             1200);
  std::vector<PlotRun> generations;
  for (int g : {1, 50, 200}) {
    const fs::path path = dir / ("pareto_" + std::to_string(g) + ".csv");
    std::ofstream out(path);
    out << "F1,F2\n";
    for (int i = 1; i <= 10; ++i) out << 1000.0 / g + 100 * i << "," << 50.0 / g + 20.0 / i << "\n";
    generations.push_back({path.string(), "generation " + std::to_string(g)});
  }
  expect_png(plot_pareto(generations, (dir / "pareto.png").string()), 1200);
}

TEST(Plots, MissingColumnNamesTheColumnAndTheFile) {
  const fs::path dir = scratch_dir("plots_missing");
  const std::string csv = write_timeseries(dir / "walk", /*with_torque=*/false);
  try {
    plot_torque({{csv, "walk"}}, (dir / "torque.png").string());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("LF_shoulder_torque"), std::string::npos) << message;
    EXPECT_NE(message.find("timeseries.csv"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir / "torque.png"));
  EXPECT_THROW(plot_torso({{(dir / "nope.csv").string(), "x"}}, (dir / "t.png").string()),
               std::runtime_error);
}

}  // namespace
}  // namespace felis::render
