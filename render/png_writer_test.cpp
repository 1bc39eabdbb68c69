#include "render/png_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "render/png_reader.hpp"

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

TEST(PngWriter, RoundTripKeepsSizeAndPixels) {
  const fs::path dir = scratch_dir("png");
  Image image(7, 5, {10, 20, 30, 255});
  image.set_pixel(6, 0, {255, 0, 0, 255});  // top-right red
  image.set_pixel(0, 4, {0, 0, 255, 255});  // bottom-left blue
  const std::string path = (dir / "frame.png").string();
  write_png(image, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixel(6, 0), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(back.pixel(0, 4), (Rgba{0, 0, 255, 255}));
  EXPECT_EQ(back.pixel(3, 2), (Rgba{10, 20, 30, 255}));
  // Only the final file is left behind (no temporary).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(PngWriter, KeepsAlphaWhenAsked) {
  const fs::path dir = scratch_dir("png_alpha");
  Image image(2, 2, {1, 2, 3, 128});
  PngOptions options;
  options.keep_alpha = true;
  write_png(image, (dir / "a.png").string(), options);
  EXPECT_EQ(read_png((dir / "a.png").string()).pixel(1, 1), (Rgba{1, 2, 3, 128}));
}

TEST(PngWriter, UnwritableDirectoryIsAClearError) {
  try {
    write_png(Image(2, 2), "/nonexistent-felis-dir/x.png");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-felis-dir"), std::string::npos);
  }
}

TEST(PngReader, NotAPngIsAnError) {
  const fs::path dir = scratch_dir("png_bad");
  {
    std::FILE* f = std::fopen((dir / "x.png").c_str(), "w");
    std::fputs("hello", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_png((dir / "x.png").string()), std::runtime_error);
}

}  // namespace
}  // namespace felis::render
