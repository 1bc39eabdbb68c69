// Running external tools (ffmpeg, gnuplot, ffprobe) without a shell: no quoting problems.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace felis::render {

struct ProcessResult {
  int exit_status = -1;      // the exit code; 128 + signal number if it was killed
  std::string error_output;  // what it wrote to stderr (and stdout if capture_stdout is false)
  std::string output;        // what it wrote to stdout when capture_stdout is true
};

// Runs argv[0] (looked up on PATH) with the given arguments in `working_directory` (empty: the
// current one) and waits for it. stdin is /dev/null. Throws std::runtime_error if the program
// cannot be started at all (e.g. not installed), naming it.
ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::string& working_directory = "", bool capture_stdout = false);

// A child process whose stdin is a pipe we write to (e.g. raw video frames into ffmpeg).
class PipedProcess {
 public:
  // Starts argv[0] (looked up on PATH); stdout and stderr go to a temporary log whose text
  // close_and_wait() returns. Throws std::runtime_error if it cannot be started.
  explicit PipedProcess(const std::vector<std::string>& argv);
  ~PipedProcess();  // if still running: closes the pipe, kills and reaps the child
  PipedProcess(const PipedProcess&) = delete;
  PipedProcess& operator=(const PipedProcess&) = delete;

  // Writes all bytes; false if the child has closed its end (exited) — never raises SIGPIPE.
  bool write_all(const void* data, std::size_t size);
  // Closes the pipe, waits for the child and returns its status and log.
  ProcessResult close_and_wait();
  // The child's process id (-1 once it has been waited for).
  int pid() const { return pid_; }

 private:
  int pid_ = -1;
  int write_fd_ = -1;
  std::string log_path_;
  int log_slot_ = -1;  // temporary_files slot of the log (removed on SIGTERM/SIGINT)
};

}  // namespace felis::render
