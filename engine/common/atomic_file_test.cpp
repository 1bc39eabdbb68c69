#include "engine/common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/common/temporary_files.hpp"

namespace felis {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("felis_atomic_file_test_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteFileAtomically, CreatesFoldersReplacesContentAndLeavesOnlyTheFile) {
  const fs::path folder = fresh_folder("replace");
  const fs::path file = folder / "deep" / "x.csv";
  write_file_atomically(file, "first\n");
  EXPECT_EQ(read(file), "first\n");
  write_file_atomically(file, "second\n");
  EXPECT_EQ(read(file), "second\n");
  EXPECT_EQ(names_in(folder / "deep"), std::vector<std::string>{"x.csv"});
}

TEST(WriteFileAtomically, AFailedRenameThrowsAndLeavesNoTemporary) {
  // A folder where the file should go: rename(2) of a file onto a folder fails (EISDIR).
  const fs::path folder = fresh_folder("failed_rename");
  fs::create_directories(folder / "taken" / "inside");
  EXPECT_THROW(write_file_atomically(folder / "taken", "text"), std::runtime_error);
  EXPECT_EQ(names_in(folder), std::vector<std::string>{"taken"});
}

TEST(WriteFileAtomically, AFailedCreateNamesTheFile) {
  const fs::path folder = fresh_folder("failed_create");
  std::ofstream(folder / "plain") << "a file, not a folder";
  try {
    write_file_atomically(folder / "plain" / "x.yaml", "text");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plain"), std::string::npos) << e.what();
  }
}

TEST(CopyFileAtomically, CopiesTheBytes) {
  const fs::path folder = fresh_folder("copy");
  const std::string bytes("\x89PNG\0\r\n", 7);
  std::ofstream(folder / "a.png", std::ios::binary) << bytes;
  copy_file_atomically(folder / "a.png", folder / "b.png");
  EXPECT_EQ(read(folder / "b.png"), bytes);
  EXPECT_EQ(names_in(folder), (std::vector<std::string>{"a.png", "b.png"}));
}

TEST(TemporarySiblingPath, UniqueBesideTheTargetKeepingTheExtension) {
  const fs::path a = temporary_sibling_path("out/video.mp4");
  const fs::path b = temporary_sibling_path("out/video.mp4");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.parent_path(), fs::path("out"));
  EXPECT_EQ(a.extension(), ".mp4");
  const std::string prefix = ".video.tmp-" + std::to_string(::getpid()) + "-";
  EXPECT_EQ(a.filename().string().rfind(prefix, 0), 0u) << a;
  EXPECT_TRUE(is_temporary_sibling(a));
  EXPECT_TRUE(is_temporary_sibling(temporary_sibling_path("Makefile")));
}

TEST(IsTemporarySibling, OnlyTemporaryNames) {
  EXPECT_TRUE(is_temporary_sibling("dir/.gen_0002.tmp-123-4.csv"));
  EXPECT_TRUE(is_temporary_sibling("dir/checkpoint.bin.tmp"));  // the older spelling
  EXPECT_FALSE(is_temporary_sibling("dir/video.mp4"));
  EXPECT_FALSE(is_temporary_sibling("dir/.hidden"));
  EXPECT_FALSE(is_temporary_sibling("dir/.x.tmp-12.csv"));
  EXPECT_FALSE(is_temporary_sibling("dir/.x.tmp-a-1.csv"));
  EXPECT_FALSE(is_temporary_sibling("dir/notes.tmp-1-2.txt"));
}

TEST(PendingFile, RemovedUnlessCommitted) {
  const fs::path folder = fresh_folder("pending");
  fs::path temporary;
  {
    PendingFile pending(folder / "a.txt");
    temporary = pending.temporary();
    std::ofstream(pending.temporary()) << "half";
    EXPECT_TRUE(fs::exists(temporary));
  }
  EXPECT_FALSE(fs::exists(temporary));
  {
    PendingFile pending(folder / "b.txt");
    std::ofstream(pending.temporary()) << "whole";
    pending.commit();
  }
  EXPECT_EQ(names_in(folder), std::vector<std::string>{"b.txt"});
  EXPECT_EQ(read(folder / "b.txt"), "whole");
}

TEST(TemporaryFiles, RemoveTrackedKillsTheWriterThenUnlinks) {
  const fs::path folder = fresh_folder("writer");
  PendingFile pending(folder / "video.mp4");
  std::ofstream(pending.temporary()) << "frames";
  const pid_t writer = ::fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {
    for (;;) ::pause();  // a writer that never ends on its own
  }
  pending.set_writer(writer);
  temporary_files::remove_tracked();
  EXPECT_FALSE(fs::exists(pending.temporary()));
  // Already reaped by remove_tracked (it waits for the writer it killed).
  EXPECT_EQ(::waitpid(writer, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

// In a child process: a SIGTERM removes the temporaries of unfinished writes, and the process
// still dies of SIGTERM (exit status 143 for a shell).
void write_then_die(const fs::path& folder, int signal_number) {
  temporary_files::remove_on_termination_signals();
  PendingFile video(folder / "video.mp4");
  std::ofstream(video.temporary()) << "frames";
  PendingFile png(folder / "snapshots.png");
  std::ofstream(png.temporary()) << "pixels";
  std::raise(signal_number);
  std::ofstream(folder / "survived") << "the signal did not end the process";
}

TEST(TemporaryFilesDeathTest, SigtermLeavesNoTemporary) {
  const fs::path folder = fresh_folder("sigterm");
  EXPECT_EXIT(write_then_die(folder, SIGTERM), ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_TRUE(names_in(folder).empty());
}

TEST(TemporaryFilesDeathTest, SigintLeavesNoTemporary) {
  const fs::path folder = fresh_folder("sigint");
  EXPECT_EXIT(write_then_die(folder, SIGINT), ::testing::KilledBySignal(SIGINT), "");
  EXPECT_TRUE(names_in(folder).empty());
}

}  // namespace
}  // namespace felis
