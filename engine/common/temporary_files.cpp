#include "engine/common/temporary_files.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace felis::temporary_files {
namespace {

// A slot is free, being filled or emptied by its owner (busy), or holds a path (ready). The
// handler reads only ready slots; their path does not change until the owner takes them back.
enum State : int { kFree = 0, kBusy = 1, kReady = 2 };

constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 1024;

struct Slot {
  std::atomic<int> state{kFree};
  std::atomic<int> writer{0};
  char path[kPathBytes] = {};
};
static_assert(std::atomic<int>::is_always_lock_free);

Slot g_slots[kSlots];

extern "C" void on_termination_signal(int signal_number) {
  remove_tracked();
  struct sigaction default_action;
  std::memset(&default_action, 0, sizeof default_action);
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  sigaction(signal_number, &default_action, nullptr);
  // The signal is blocked while its handler runs: unblock it so the re-raise ends the process.
  sigset_t unblock;
  sigemptyset(&unblock);
  sigaddset(&unblock, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &unblock, nullptr);
  raise(signal_number);
}

}  // namespace

int track(const char* path) {
  const std::size_t length = std::strlen(path);
  if (length >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kBusy)) continue;
    std::memcpy(g_slots[i].path, path, length + 1);
    g_slots[i].writer.store(0);
    g_slots[i].state.store(kReady);
    return i;
  }
  return -1;
}

void set_writer(int slot, int pid) {
  if (slot >= 0 && slot < kSlots) g_slots[slot].writer.store(pid);
}

void untrack(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  g_slots[slot].state.store(kBusy);
  g_slots[slot].writer.store(0);
  g_slots[slot].state.store(kFree);
}

void remove_tracked() {
  const int saved_errno = errno;
  for (Slot& slot : g_slots) {
    if (slot.state.load() != kReady) continue;
    const int writer = slot.writer.load();
    if (writer > 0 && ::kill(writer, SIGKILL) == 0) ::waitpid(writer, nullptr, 0);
    ::unlink(slot.path);
  }
  errno = saved_errno;
}

void remove_on_termination_signals() { set_termination_handler(on_termination_signal); }

}  // namespace felis::temporary_files

namespace felis {

void set_termination_handler(void (*handler)(int), struct sigaction* previous_term,
                             struct sigaction* previous_int) {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGTERM);
  sigaddset(&action.sa_mask, SIGINT);
  sigaction(SIGTERM, &action, previous_term);
  sigaction(SIGINT, &action, previous_int);
}

}  // namespace felis
