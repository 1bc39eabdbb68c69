// What the runner tests share: scratch folders, whole-file reads, generation tables, and a run in
// a child process that is killed with SIGKILL at a chosen moment.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace felis::optimize {

/// An empty folder <temp>/<suite>/<name>.
inline std::filesystem::path fresh_test_folder(const std::string& suite, const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / suite / name;
  std::filesystem::remove_all(folder);
  return folder;
}

/// A whole file ("" if it cannot be read).
inline std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Rows of a gen_NNNN.csv as numbers (header dropped).
inline std::vector<std::vector<double>> read_rows(const std::filesystem::path& file) {
  std::istringstream text(read(file));
  std::string line;
  std::getline(text, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(text, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

/// Runs `run()` in a child process and SIGKILLs it once `trigger()` returns true (polled every
/// millisecond), or lets it end on its own (then it must have succeeded).
template <typename Run, typename Trigger>
void run_in_child_and_kill(const Run& run, const Trigger& trigger) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      run();
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (trigger()) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child run failed";
}

}  // namespace felis::optimize
