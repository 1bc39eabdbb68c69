#include "render/video_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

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

Image moving_square(int width, int height, int frame) {
  Image image(width, height, {30, 30, 60, 255});
  for (int y = 10; y < 30 && y < height; ++y) {
    for (int x = frame; x < frame + 20 && x < width; ++x) image.set_pixel(x, y, {250, 200, 0, 255});
  }
  return image;
}

// "key=value" lines of ffprobe's default output format.
std::string probe_value(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  }
  return {};
}

TEST(VideoWriter, ThirtyFramesAtThirtyFpsLastOneSecond) {
  const fs::path dir = scratch_dir("video");
  const std::string path = (dir / "clip.mp4").string();
  std::vector<std::pair<int, int>> progress;
  VideoOptions options;
  options.fps = 30;
  options.expected_frames = 30;
  options.progress = [&](int done, int total) { progress.emplace_back(done, total); };
  VideoWriter video(path, 160, 120, options);
  for (int i = 0; i < 30; ++i) video.add_frame(moving_square(160, 120, i * 4));
  video.finish();
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  ASSERT_EQ(progress.size(), 30u);
  EXPECT_EQ(progress.back(), (std::pair<int, int>{30, 30}));

  const ProcessResult probe =
      run_process({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                   "-show_entries", "stream=nb_read_frames,width,height:format=duration", "-of",
                   "default=noprint_wrappers=1", path},
                  "", true);
  ASSERT_EQ(probe.exit_status, 0) << probe.error_output;
  EXPECT_EQ(probe_value(probe.output, "nb_read_frames"), "30");
  EXPECT_EQ(probe_value(probe.output, "width"), "160");
  EXPECT_EQ(probe_value(probe.output, "height"), "120");
  EXPECT_NEAR(std::stod(probe_value(probe.output, "duration")), 1.0, 0.02);
}

TEST(VideoWriter, MissingFfmpegIsAClearError) {
  VideoOptions options;
  options.ffmpeg = "felis-no-such-ffmpeg";
  try {
    VideoWriter video((scratch_dir("video_missing") / "x.mp4").string(), 32, 32, options);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("felis-no-such-ffmpeg"), std::string::npos) << e.what();
  }
}

TEST(VideoWriter, FailingFfmpegLeavesNoFile) {
  const std::string path = "/nonexistent-felis-dir/clip.mp4";
  bool threw = false;
  try {
    VideoWriter video(path, 32, 32);
    for (int i = 0; i < 5; ++i) video.add_frame(Image(32, 32));
    video.finish();
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
  }
  EXPECT_TRUE(threw);
  EXPECT_FALSE(fs::exists(path));
}

TEST(VideoWriter, AbandonedWriterLeavesNoHalfWrittenFile) {
  const fs::path dir = scratch_dir("video_abandon");
  {
    VideoWriter video((dir / "clip.mp4").string(), 33, 21);  // odd size gets padded
    for (int i = 0; i < 3; ++i) video.add_frame(moving_square(33, 21, i));
    EXPECT_THROW(video.add_frame(Image(10, 10)), std::invalid_argument);
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 0);
}

}  // namespace
}  // namespace felis::render
