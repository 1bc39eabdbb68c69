#include "engine/optimize/tear_down_signal.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace felis::optimize {
namespace {

std::filesystem::path fresh_folder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "felis_tear_down_test" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Raises the signals with this process's stderr (fd 2) sent to `capture`, as mpirun's pipe
// would receive it, and returns what was written there.
std::string stderr_while_raising(const std::filesystem::path& capture,
                                 std::initializer_list<int> signals) {
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int file = ::open(capture.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(file, STDERR_FILENO);
  ::close(file);
  for (int signal_number : signals) std::raise(signal_number);  // handled before raise returns
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  return file_text(capture);
}

class TearDownSignal : public ::testing::Test {
 protected:
  void SetUp() override { tear_down::install(); }
  void TearDown() override { tear_down::uninstall(); }
};

TEST_F(TearDownSignal, HandlerWritesTheArmedMessageToStderrAndAppendsItToTheLog) {
  const auto folder = fresh_folder("armed");
  const auto log = folder / "optimize.log";
  std::ofstream(log) << "generation 1/8\n";
  tear_down::arm("stopped by TERM", "stopped by INT", log);
  EXPECT_FALSE(tear_down::torn_down());

  const std::string said = stderr_while_raising(folder / "stderr", {SIGTERM});
  EXPECT_EQ(said, "felis: error: stopped by TERM\n");
  EXPECT_EQ(file_text(log), "generation 1/8\nstopped: stopped by TERM\n");
  EXPECT_TRUE(tear_down::torn_down());
  EXPECT_EQ(tear_down::signal_number(), SIGTERM);
  EXPECT_TRUE(tear_down::reported());
  EXPECT_EQ(tear_down::message(), "stopped by TERM");
}

TEST_F(TearDownSignal, SigintSaysItsOwnMessageAndOnlyTheFirstSignalIsReported) {
  const auto folder = fresh_folder("twice");
  const auto log = folder / "optimize.log";
  tear_down::arm("stopped by TERM", "stopped by INT", log);
  const std::string said = stderr_while_raising(folder / "stderr", {SIGINT, SIGTERM, SIGINT});
  EXPECT_EQ(said, "felis: error: stopped by INT\n");
  EXPECT_EQ(file_text(log), "stopped: stopped by INT\n");
  EXPECT_EQ(tear_down::signal_number(), SIGINT);
  EXPECT_EQ(tear_down::message(), "stopped by INT");
}

TEST_F(TearDownSignal, TheLastArmedReportIsTheOneWritten) {
  const auto folder = fresh_folder("rearmed");
  tear_down::arm("early", "early", {});
  tear_down::arm("late", "late", folder / "optimize.log");
  EXPECT_EQ(stderr_while_raising(folder / "stderr", {SIGTERM}), "felis: error: late\n");
  EXPECT_EQ(file_text(folder / "optimize.log"), "stopped: late\n");
}

TEST_F(TearDownSignal, LogReplacedAfterArmingIsTheNewFileThatGetsTheLine) {
  // A fresh run deletes the previous optimize.log after the report is armed.
  const auto folder = fresh_folder("replaced");
  const auto log = folder / "optimize.log";
  std::ofstream(log) << "previous run\n";
  tear_down::arm("stopped", "stopped", log);
  std::filesystem::remove(log);
  std::ofstream(log) << "this run\n";
  stderr_while_raising(folder / "stderr", {SIGTERM});
  EXPECT_EQ(file_text(log), "this run\nstopped: stopped\n");
}

TEST_F(TearDownSignal, UnwritableLogStillLeavesTheMessageOnStderr) {
  const auto folder = fresh_folder("no_log_folder");
  tear_down::arm("stopped", "stopped", folder / "missing" / "optimize.log");
  EXPECT_EQ(stderr_while_raising(folder / "stderr", {SIGTERM}), "felis: error: stopped\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "missing"));
  EXPECT_TRUE(tear_down::reported());
}

TEST_F(TearDownSignal, WithoutAReportTheSignalIsOnlyNoted) {
  const auto folder = fresh_folder("unarmed");
  EXPECT_EQ(stderr_while_raising(folder / "stderr", {SIGTERM}), "");
  EXPECT_TRUE(tear_down::torn_down());
  EXPECT_FALSE(tear_down::reported());
  EXPECT_EQ(tear_down::message(), "");
}

// In a child process (a death test): the worker outlives SIGTERM by the grace, then SIGALRM's
// default action ends it. It says so on stderr after the signals, and counts the seconds.
void worker_outlives_sigterm(unsigned grace_seconds) {
  tear_down::install_worker(grace_seconds);
  const auto start = std::chrono::steady_clock::now();
  std::raise(SIGTERM);
  std::raise(SIGTERM);  // a second signal does not restart the alarm
  std::fprintf(stderr, "alive after SIGTERM\n");
  for (;;) {
    ::pause();
    const auto elapsed = std::chrono::steady_clock::now() - start;
    std::fprintf(stderr, "woke after %lld ms\n",
                 static_cast<long long>(
                     std::chrono::duration_cast<std::chrono::milliseconds>(elapsed).count()));
  }
}

TEST(TearDownSignalWorker, LivesOnAfterSigtermUntilItsAlarm) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EXIT(worker_outlives_sigterm(1), ::testing::KilledBySignal(SIGALRM),
              "^alive after SIGTERM\n$");
  // alarm(1) fires no earlier than a second after it was set.
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(1000));
}

TEST(TearDownSignalWorker, NotesTheSignalAndWritesNothing) {
  tear_down::install_worker(1000);
  std::string said;
  {
    const auto folder = fresh_folder("worker");
    said = stderr_while_raising(folder / "stderr", {SIGINT});
  }
  ::alarm(0);  // cancel the worker's alarm in this test process
  tear_down::uninstall();
  EXPECT_EQ(said, "");
  EXPECT_TRUE(tear_down::torn_down());
  EXPECT_EQ(tear_down::signal_number(), SIGINT);
  EXPECT_FALSE(tear_down::reported());
}

TEST(TearDownSignalInstall, UninstallRestoresThePreviousHandler) {
  struct sigaction before;
  sigaction(SIGTERM, nullptr, &before);
  tear_down::install();
  struct sigaction during;
  sigaction(SIGTERM, nullptr, &during);
  EXPECT_NE(during.sa_handler, before.sa_handler);
  tear_down::uninstall();
  struct sigaction after;
  sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
}

}  // namespace
}  // namespace felis::optimize
