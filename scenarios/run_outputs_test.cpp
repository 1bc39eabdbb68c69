#include "scenarios/run_outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "engine/common/csv.hpp"
#include "render/png_reader.hpp"
#include "render/subprocess.hpp"
#include "scenarios/runner.hpp"
#include "scenarios/scenario_loader.hpp"

namespace felis::scenarios {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("felis_run_outputs_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string probe_value(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  return {};
}

// Frame count and duration (s) of a video, as ffprobe decodes it.
std::pair<int, double> probe_video(const fs::path& video) {
  const render::ProcessResult probe =
      render::run_process({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                           "-show_entries", "stream=nb_read_frames:format=duration", "-of",
                           "default=noprint_wrappers=1", video.string()},
                          "", true);
  EXPECT_EQ(probe.exit_status, 0) << probe.error_output;
  return {std::stoi(probe_value(probe.output, "nb_read_frames")),
          std::stod(probe_value(probe.output, "duration"))};
}

std::vector<std::string> folder_listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

body::BodyState box_at(double x, double time) {
  body::BodyState state;
  state.time = time;
  body::ShapePose torso;
  torso.size = {0.34, 0.12, 0.1};
  torso.position = {x, 0.0, 0.25};
  state.shapes.push_back(torso);
  state.torso_position = torso.position;
  return state;
}

TEST(SnapshotTimes, EvenFromStartToEnd) {
  const std::vector<double> times = snapshot_times(5.0, 8);
  ASSERT_EQ(times.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(times[i], 5.0 * i / 7.0);
  EXPECT_EQ(snapshot_times(4.0, 1), std::vector<double>{2.0});
  EXPECT_TRUE(snapshot_times(4.0, 0).empty());
}

TEST(VideoFrameCount, RealTimeLength) {
  EXPECT_EQ(video_frame_count(4.0, 30.0), 120);  // a 4 s run is a 4 s video
  EXPECT_EQ(video_frame_count(5.0, 30.0), 150);
  EXPECT_EQ(video_frame_count(0.5, 60.0), 30);
}

TEST(CameraFor, ViewAndSizeFromTheOutputSection) {
  OutputSpec output;
  output.camera = "front";
  output.width = 320;
  output.height = 200;
  const render::CameraSpec camera = camera_for(output);
  EXPECT_EQ(camera.view, render::CameraSpec::View::front);
  EXPECT_EQ(camera.width, 320);
  EXPECT_EQ(camera.height, 200);
  output.camera = "side";
  EXPECT_EQ(camera_for(output).view, render::CameraSpec::View::side);
  output.camera = "oblique";
  EXPECT_EQ(camera_for(output).view, render::CameraSpec::View::oblique);
}

TEST(RunRenderer, OneSecondAtThirtyFpsGivesThirtyFramesAndTheStrip) {
  const fs::path dir = scratch_dir("one_second");
  OutputSpec output;
  output.video = true;
  output.snapshots = true;
  output.snapshot_count = 4;
  output.width = 160;
  output.height = 120;
  output.snapshot_downsample = 2;
  const double dt = 0.001;
  RunRenderer pictures(output, dir, 1.0, dt, false);
  EXPECT_EQ(pictures.video_frames_expected(), 30);
  int renders_due = 0;
  for (int k = 1; k <= 1000; ++k) {  // the observer sees t = dt, 2 dt, ... 1 s
    const double time = k * dt;
    if (!pictures.frame_due(time)) continue;
    ++renders_due;
    pictures.capture(box_at(0.3 * time, time), time);
  }
  // 30 video frames (k / 30 s, k = 0..29) plus the 1 s snapshot, which no video frame covers.
  EXPECT_EQ(renders_due, 31);
  const std::vector<fs::path> written = pictures.finish();
  EXPECT_EQ(pictures.video_frames_written(), 30);

  // Snapshots due at 0, 1/3, 2/3, 1 s, each taken at the first step from half a step before.
  const std::vector<double> taken = pictures.snapshot_times_taken();
  ASSERT_EQ(taken.size(), 4u);
  EXPECT_NEAR(taken[0], 0.001, 1e-12);
  EXPECT_NEAR(taken[1], 0.333, 1e-12);
  EXPECT_NEAR(taken[2], 0.667, 1e-12);
  EXPECT_NEAR(taken[3], 1.000, 1e-12);

  EXPECT_EQ(folder_listing(dir), (std::vector<std::string>{"snapshots.png", "video.mp4"}));
  EXPECT_EQ(written.size(), 2u);
  const auto [frames, duration] = probe_video(dir / "video.mp4");
  EXPECT_EQ(frames, 30);
  EXPECT_NEAR(duration, 1.0, 0.02);

  // Four 80 x 60 cells (160 x 120 halved) in one row with 4 px gaps around and between.
  const render::Image strip = render::read_png((dir / "snapshots.png").string());
  EXPECT_EQ(strip.width, 4 * 80 + 5 * 4);
  EXPECT_EQ(strip.height, 60 + 2 * 4);
}

TEST(RunRenderer, AnUnfinishedRunLeavesNoFiles) {
  const fs::path dir = scratch_dir("unfinished");
  {
    OutputSpec output;
    output.video = true;
    output.width = 64;
    output.height = 48;
    RunRenderer pictures(output, dir, 1.0, 0.001, false);
    for (int k = 1; k <= 100; ++k) pictures.capture(box_at(0.0, k * 0.001), k * 0.001);
  }  // destroyed as if the episode had thrown
  EXPECT_TRUE(folder_listing(dir).empty());
}

ScenarioSpec short_stand(const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = {"duration=0.5"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return load_scenario(fs::path(FELIS_SOURCE_DIR) / "configs/stand.yaml", overrides);
}

TEST(RunScenario, WritesVideoSnapshotsAndThePlotsTheColumnsAllow) {
  const fs::path dir = scratch_dir("stand_run");
  const ScenarioSpec spec =
      short_stand({"output.video=true", "output.snapshots=true", "output.plots=true",
                   "output.width=160", "output.height=120"});
  RunOptions options;
  options.out_dir = dir;
  options.progress = false;
  run_scenario(spec, options);
  for (const char* file :
       {"timeseries.csv", "summary.yaml", "video.mp4", "snapshots.png", "torso.png", "torso.gp",
        "torque.png", "torque.gp", "gait.png", "gait.gp"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  EXPECT_FALSE(fs::exists(dir / "pf.png"));  // the posture harness records no PF signals
  const auto [frames, duration] = probe_video(dir / "video.mp4");
  EXPECT_EQ(frames, 15);  // 0.5 s at 30 fps
  EXPECT_NEAR(duration, 0.5, 0.02);
  for (const std::string& name : folder_listing(dir))
    EXPECT_NE(name[0], '.') << "temporary file left: " << name;
}

TEST(RunScenario, NoRenderSkipsVideoAndSnapshots) {
  const fs::path dir = scratch_dir("no_render");
  const ScenarioSpec spec = short_stand({"output.video=true", "output.snapshots=true"});
  RunOptions options;
  options.out_dir = dir;
  options.render = false;
  options.progress = false;
  run_scenario(spec, options);
  EXPECT_EQ(folder_listing(dir), (std::vector<std::string>{"summary.yaml", "timeseries.csv"}));
}

TEST(WriteRunPlots, ThePlotSetFollowsTheColumns) {
  const fs::path dir = scratch_dir("plot_set");
  {
    std::ofstream csv(dir / "timeseries.csv");
    csv << "t,torso_ax,torso_vx\n";
    for (int i = 0; i < 20; ++i) csv << i * 0.01 << "," << (i % 3) * 0.1 << "," << 0.02 * i << "\n";
  }
  const PlotReport report = write_run_plots(dir / "timeseries.csv", dir);
  ASSERT_EQ(report.written.size(), 1u);
  EXPECT_EQ(report.written[0].filename(), "torso.png");
  EXPECT_TRUE(fs::exists(dir / "torso.gp"));
  ASSERT_EQ(report.skipped.size(), 3u);
  EXPECT_NE(report.skipped[0].find("torque.png: no column 'LF_shoulder_torque'"), std::string::npos)
      << report.skipped[0];
  EXPECT_NE(report.skipped[1].find("pf.png: no column 'LF_pf1'"), std::string::npos);
  EXPECT_NE(report.skipped[2].find("gait.png: no column 'LF_stance'"), std::string::npos);
}

TEST(FirstMissingColumn, NamesTheFirstAbsentOne) {
  const fs::path dir = scratch_dir("missing_column");
  std::ofstream(dir / "a.csv") << "t, x ,y\n0,1,2\n";
  const std::vector<std::string> header = CsvTable::read_header(dir / "a.csv");
  EXPECT_EQ(first_missing_column(header, {"t", "x", "y"}), "");
  EXPECT_EQ(first_missing_column(header, {"t", "z", "w"}), "z");
}

}  // namespace
}  // namespace felis::scenarios
