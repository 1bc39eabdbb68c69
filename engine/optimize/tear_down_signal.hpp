// Rank 0's SIGTERM/SIGINT handler (the MPI job being torn down, docs/cluster.md "Faults"). It
// writes rank 0's message itself, from the handler, with write(2): OpenMPI 4.1's mpirun sends
// SIGKILL as soon as any rank exits after its SIGTERM (its one-second grace is a sleep() that the
// SIGCHLD of the first rank to die cuts short), so rank 0 often has a few milliseconds, not
// enough to unwind to main and print. No MPI here: the handler is tested without a job.
#pragma once

#include <filesystem>
#include <string>

namespace felis::optimize::tear_down {

/// Installs the handler for SIGTERM and SIGINT, remembering the previous ones; starts with no
/// report and no signal noted. Call uninstall() before installing again.
void install();
/// Restores the previous handlers and forgets the report (the flags stay).
void uninstall();

/// What the handler writes when the first SIGTERM or SIGINT arrives: `message_term` (or
/// `message_int` for SIGINT) as "felis: error: <message>\n" to stderr and, unless `log` is
/// empty, as "stopped: <message>\n" appended to `log` (created if missing, opened only then, so
/// a file deleted and recreated meanwhile is still the one written). Composed here, outside the
/// handler; replaces the previous report. Later signals write nothing more.
void arm(const std::string& message_term, const std::string& message_int,
         const std::filesystem::path& log);

/// True once SIGTERM or SIGINT has arrived (since install).
bool torn_down();
/// The first such signal (0 if none).
int signal_number();
/// True once the handler has written an armed report (at most once).
bool reported();
/// The armed message for the signal that arrived ("" if none was armed).
std::string message();

}  // namespace felis::optimize::tear_down
