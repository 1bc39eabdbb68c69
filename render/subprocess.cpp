#include "render/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/common/temporary_files.hpp"

extern char** environ;

namespace felis::render {

namespace {

std::string make_log_file() {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmpdir != nullptr && *tmpdir ? tmpdir : "/tmp") + "/felis-process-XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
    throw std::runtime_error("cannot create a temporary log file: " +
                             std::string(std::strerror(errno)));
  ::close(fd);
  return pattern;
}

std::string read_and_remove(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path.c_str());
  return text.str();
}

int decode_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

int wait_for(int pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return decode_status(status);
}

std::vector<char*> c_arguments(const std::vector<std::string>& argv) {
  std::vector<char*> arguments;
  for (const std::string& a : argv) arguments.push_back(const_cast<char*>(a.c_str()));
  arguments.push_back(nullptr);
  return arguments;
}

[[noreturn]] void throw_spawn_error(const std::string& program, int error) {
  std::string message = "cannot run '" + program + "': " + std::strerror(error);
  if (error == ENOENT) message += " (is it installed and on PATH?)";
  throw std::runtime_error(message);
}

// RAII for posix_spawn_file_actions_t.
struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
};

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::string& working_directory, bool capture_stdout) {
  if (argv.empty()) throw std::invalid_argument("run_process: empty command");
  const std::string error_log = make_log_file();
  const std::string output_log = capture_stdout ? make_log_file() : error_log;
  SpawnActions spawn;
  if (!working_directory.empty()) {
    posix_spawn_file_actions_addchdir_np(&spawn.actions, working_directory.c_str());
  }
  posix_spawn_file_actions_addopen(&spawn.actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&spawn.actions, 1, output_log.c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&spawn.actions, 2, error_log.c_str(),
                                   O_WRONLY | (capture_stdout ? O_TRUNC : O_APPEND), 0);
  auto arguments = c_arguments(argv);
  pid_t pid = -1;
  const int error =
      ::posix_spawnp(&pid, argv[0].c_str(), &spawn.actions, nullptr, arguments.data(), environ);
  if (error != 0) {
    std::remove(error_log.c_str());
    if (capture_stdout) std::remove(output_log.c_str());
    throw_spawn_error(argv[0], error);
  }
  ProcessResult result;
  result.exit_status = wait_for(pid);
  if (capture_stdout) result.output = read_and_remove(output_log);
  result.error_output = read_and_remove(error_log);
  return result;
}

PipedProcess::PipedProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("PipedProcess: empty command");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error("PipedProcess: pipe failed: " + std::string(std::strerror(errno)));
  }
  log_path_ = make_log_file();
  log_slot_ = temporary_files::track(log_path_.c_str());
  SpawnActions spawn;
  posix_spawn_file_actions_adddup2(&spawn.actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&spawn.actions, 1, log_path_.c_str(), O_WRONLY | O_APPEND, 0);
  posix_spawn_file_actions_adddup2(&spawn.actions, 1, 2);
  auto arguments = c_arguments(argv);
  pid_t pid = -1;
  const int error =
      ::posix_spawnp(&pid, argv[0].c_str(), &spawn.actions, nullptr, arguments.data(), environ);
  ::close(fds[0]);
  if (error != 0) {
    ::close(fds[1]);
    std::remove(log_path_.c_str());
    temporary_files::untrack(log_slot_);
    throw_spawn_error(argv[0], error);
  }
  pid_ = pid;
  temporary_files::set_writer(log_slot_, pid_);
  write_fd_ = fds[1];
}

PipedProcess::~PipedProcess() {
  if (write_fd_ >= 0) ::close(write_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_for(pid_);
  }
  if (!log_path_.empty()) std::remove(log_path_.c_str());
  temporary_files::untrack(log_slot_);
}

bool PipedProcess::write_all(const void* data, std::size_t size) {
  if (write_fd_ < 0) return false;
  // Block SIGPIPE on this thread while writing; swallow the one a closed pipe raises.
  sigset_t pipe_signal, old_mask, pending;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &old_mask);
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;

  const auto* bytes = static_cast<const char*>(data);
  bool ok = true;
  int write_error = 0;
  while (size > 0) {
    const ssize_t written = ::write(write_fd_, bytes, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      write_error = errno;
      ok = false;
      break;
    }
    bytes += written;
    size -= static_cast<std::size_t>(written);
  }
  if (!ok && write_error == EPIPE && !was_pending) {
    const struct timespec no_wait = {0, 0};
    sigtimedwait(&pipe_signal, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return ok;
}

ProcessResult PipedProcess::close_and_wait() {
  ProcessResult result;
  if (write_fd_ >= 0) {
    ::close(write_fd_);
    write_fd_ = -1;
  }
  if (pid_ > 0) {
    result.exit_status = wait_for(pid_);
    pid_ = -1;
  }
  if (!log_path_.empty()) {
    result.error_output = read_and_remove(log_path_);
    log_path_.clear();
    temporary_files::untrack(log_slot_);
    log_slot_ = -1;
  }
  return result;
}

}  // namespace felis::render
