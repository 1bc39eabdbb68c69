// The SIGTERM/SIGINT handlers of an MPI job being torn down (docs/cluster.md "Faults"). OpenMPI
// 4.1's mpirun sends SIGTERM, then sleep()s odls_base_sigkill_timeout (1 s) and sends SIGKILL;
// the first SIGCHLD cuts that sleep short, so a rank that dies at once on SIGTERM has rank 0
// SIGKILLed milliseconds after its own SIGTERM. Hence:
// - rank 0 (install) writes its message from the handler itself, with write(2), to stderr and to
//   optimize.log, instead of unwinding to main first;
// - a worker (install_worker) does not die on SIGTERM: it lives on for a grace longer than
//   mpirun's, so that rank 0's exit (or the end of the sleep) is what ends the wait.
// No MPI here: the handlers are tested without a job.
#pragma once

#include <filesystem>
#include <string>

namespace felis::optimize::tear_down {

/// Installs the handler for SIGTERM and SIGINT, remembering the previous ones; starts with no
/// report and no signal noted. Call uninstall() before installing again.
void install();
/// A worker rank's handler instead: the first SIGTERM or SIGINT starts alarm(grace_seconds) and
/// the process goes on; SIGALRM (set to its default action) then ends it, unless mpirun's
/// SIGKILL has come first. Writes nothing. Call uninstall() before installing again.
void install_worker(unsigned grace_seconds);
/// Restores the previous handlers and forgets the report (the flags and a pending alarm stay).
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
