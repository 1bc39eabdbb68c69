// A snapshot serves the texts its first loads read, base files included, whatever the disk says
// later; without a scope, loads read the disk as before.
#include "scenarios/config/file_snapshot.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "scenarios/config/config_test_support.hpp"
#include "scenarios/config/document.hpp"

namespace felis::config {
namespace {

using testing::ScratchDirectory;

double mass_of(const std::filesystem::path& file) {
  return Document::load(file).root().map("torso").number("mass");
}
double size_of(const std::filesystem::path& file) {
  return Document::load(file).root().number("size");
}

TEST(FileSnapshot, ReplaysTheRecordedTextsAfterTheFilesChange) {
  ScratchDirectory scratch;
  scratch.write("cat.yaml", "torso: {mass: 3.3}\nsize: 1\n");
  const auto walking = scratch.write("walking.yaml", "base: cat.yaml\nsize: 2\n");
  FileSnapshot snapshot;
  {
    FileSnapshotScope record(snapshot, /*record=*/true);
    EXPECT_DOUBLE_EQ(mass_of(walking), 3.3);
  }
  EXPECT_EQ(snapshot.size(), 2u);  // the file and its base
  scratch.write("cat.yaml", "torso: {mass: 9.9}\nsize: 1\n");
  scratch.write("walking.yaml", "base: cat.yaml\nsize: 7\n");
  {
    const FileSnapshotScope replay(static_cast<const FileSnapshot&>(snapshot));
    EXPECT_DOUBLE_EQ(mass_of(walking), 3.3);
    EXPECT_DOUBLE_EQ(size_of(walking), 2.0);
  }
  // No scope: the disk as it is now.
  EXPECT_DOUBLE_EQ(mass_of(walking), 9.9);
  EXPECT_DOUBLE_EQ(size_of(walking), 7.0);
}

TEST(FileSnapshot, AScopeIsPerThreadAndAMissingFileComesFromDisk) {
  ScratchDirectory scratch;
  const auto a = scratch.write("a.yaml", "torso: {mass: 1}\n");
  const auto b = scratch.write("b.yaml", "torso: {mass: 2}\n");
  FileSnapshot snapshot;
  {
    FileSnapshotScope record(snapshot, true);
    mass_of(a);
  }
  scratch.write("a.yaml", "torso: {mass: 10}\n");
  scratch.write("b.yaml", "torso: {mass: 20}\n");
  const FileSnapshotScope replay(static_cast<const FileSnapshot&>(snapshot));
  EXPECT_DOUBLE_EQ(mass_of(a), 1.0);
  EXPECT_DOUBLE_EQ(mass_of(b), 20.0);  // not recorded: read from disk, and not recorded now
  EXPECT_EQ(snapshot.size(), 1u);
  double other_thread = 0.0;
  std::thread([&] { other_thread = mass_of(a); }).join();
  EXPECT_DOUBLE_EQ(other_thread, 10.0);  // the scope belongs to this thread only
}

}  // namespace
}  // namespace felis::config
