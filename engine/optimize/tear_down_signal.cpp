#include "engine/optimize/tear_down_signal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/common/temporary_files.hpp"

namespace felis::optimize::tear_down {

namespace {

// Everything the handler writes, composed beforehand: it only reads these strings.
struct Report {
  std::string stderr_text[2];  // [0] SIGTERM, [1] SIGINT
  std::string log_text[2];
  std::string message[2];
  std::string log_path;  // empty: no log
};

// Any thread may take the signal, so the state is lock-free atomics, not sig_atomic_t.
std::atomic<int> g_signal{0};
std::atomic<bool> g_reported{false};
std::atomic<bool> g_writing{false};
std::atomic<const Report*> g_report{nullptr};
static_assert(std::atomic<const Report*>::is_always_lock_free);
static_assert(std::atomic<int>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);

// Armed reports stay alive until exit: a handler running on another thread may still read one
// that a later arm() has replaced.
std::mutex g_reports_mutex;
std::vector<std::unique_ptr<const Report>> g_reports;

std::atomic<bool> g_alarm_set{false};
std::atomic<unsigned> g_grace_seconds{0};
static_assert(std::atomic<unsigned>::is_always_lock_free);

struct sigaction g_previous_term, g_previous_int, g_previous_alarm;
bool g_alarm_replaced = false;

void write_all(int descriptor, const std::string& text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(descriptor, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return;  // nowhere to say it: nothing better to do in a handler
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

// Writes the report first and raises the flag after, so that whoever sees torn_down() also sees
// the report written. SIGTERM and SIGINT are blocked while it runs (no nesting on one thread).
extern "C" void on_tear_down_signal(int signal_number) {
  const int saved_errno = errno;
  const Report* report = g_report.load();
  if (report != nullptr && !g_writing.exchange(true)) {
    const int which = signal_number == SIGINT ? 1 : 0;
    write_all(STDERR_FILENO, report->stderr_text[which]);
    if (!report->log_path.empty()) {
      const int log =
          ::open(report->log_path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
      if (log >= 0) {
        write_all(log, report->log_text[which]);
        ::close(log);
      }
    }
    g_reported.store(true);
  }
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number);
  errno = saved_errno;
}

// A worker lives on for the grace, so that its exit does not end mpirun's wait before the SIGKILL
// (see the header); SIGALRM, left to its default action, ends it then.
extern "C" void on_worker_tear_down_signal(int signal_number) {
  const int saved_errno = errno;
  if (!g_alarm_set.exchange(true)) ::alarm(g_grace_seconds.load());
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number);
  errno = saved_errno;
}

void set_handlers(void (*handler)(int)) {
  set_termination_handler(handler, &g_previous_term, &g_previous_int);
}

void reset_flags() {
  g_report.store(nullptr);
  g_signal.store(0);
  g_reported.store(false);
  g_writing.store(false);
  g_alarm_set.store(false);
}

}  // namespace

void install() {
  reset_flags();
  set_handlers(on_tear_down_signal);
}

void install_worker(unsigned grace_seconds) {
  reset_flags();
  g_grace_seconds.store(grace_seconds);
  struct sigaction default_action;
  std::memset(&default_action, 0, sizeof default_action);
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  sigaction(SIGALRM, &default_action, &g_previous_alarm);
  g_alarm_replaced = true;
  set_handlers(on_worker_tear_down_signal);
}

void uninstall() {
  sigaction(SIGTERM, &g_previous_term, nullptr);
  sigaction(SIGINT, &g_previous_int, nullptr);
  if (g_alarm_replaced) sigaction(SIGALRM, &g_previous_alarm, nullptr);  // a pending alarm stays
  g_alarm_replaced = false;
  g_report.store(nullptr);
}

void arm(const std::string& message_term, const std::string& message_int,
         const std::filesystem::path& log) {
  auto report = std::make_unique<Report>();
  const std::string* messages[2] = {&message_term, &message_int};
  for (int which = 0; which < 2; ++which) {
    report->message[which] = *messages[which];
    report->stderr_text[which] = "felis: error: " + *messages[which] + "\n";
    report->log_text[which] = "stopped: " + *messages[which] + "\n";
  }
  report->log_path = log.string();
  std::lock_guard<std::mutex> lock(g_reports_mutex);
  g_reports.push_back(std::move(report));
  g_report.store(g_reports.back().get());
}

bool torn_down() { return g_signal.load() != 0; }

int signal_number() { return g_signal.load(); }

bool reported() { return g_reported.load(); }

std::string message() {
  const Report* report = g_report.load();
  if (report == nullptr || !torn_down()) return "";
  return report->message[signal_number() == SIGINT ? 1 : 0];
}

}  // namespace felis::optimize::tear_down
