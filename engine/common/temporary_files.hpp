// Temporary files that a SIGTERM or SIGINT must not leave behind. A fixed table of slots that a
// signal handler can read without locks or allocation: it kills the child writing a file (ffmpeg),
// then unlinks the file.
#pragma once

namespace felis::temporary_files {

/// Adds `path` to the table; returns its slot, or -1 when all slots are taken or the path is too
/// long (the file is then only removed by its owner, not on a signal).
int track(const char* path);
/// Names the child process writing the file in `slot` (killed before the file is unlinked).
void set_writer(int slot, int pid);
/// Forgets `slot` (after the file was renamed into place or removed). -1 is ignored.
void untrack(int slot);

/// Kills the writers and unlinks every tracked file. Async-signal-safe.
void remove_tracked();

/// Installs a SIGTERM and SIGINT handler that calls remove_tracked() and then dies of the same
/// signal (default action), so the exit status is unchanged. For `felis` itself. The MPI
/// tear-down handler (engine/optimize/tear_down_signal.hpp) replaces it while a job runs: that
/// one lets the process unwind, and each PendingFile removes its own temporary on the way.
void remove_on_termination_signals();

}  // namespace felis::temporary_files

struct sigaction;

namespace felis {

/// Installs `handler` for SIGTERM and SIGINT, with both blocked while it runs (no nesting on one
/// thread); stores the previous actions in `previous_term` / `previous_int` when given.
void set_termination_handler(void (*handler)(int), struct sigaction* previous_term = nullptr,
                             struct sigaction* previous_int = nullptr);

}  // namespace felis
