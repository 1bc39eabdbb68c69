// The MPI job of `felis optimize --mpi`: initialisation and finalisation, this process's rank,
// and how the job ends. This header does not include mpi.h (only engine/optimize's mpi_*.cpp
// files do); in a build without MPI, every entry point but mpi_available() throws
// MpiUnavailable. Protocol and fault behaviour: docs/cluster.md.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace felis::optimize {

/// True if this build of felis has MPI (CMake found it at configure time).
bool mpi_available();

/// Thrown when MPI is asked for but this felis was built without it.
class MpiUnavailable : public std::runtime_error {
 public:
  MpiUnavailable();
};

/// Thrown on rank 0 when the job is being torn down under it: mpirun (or SLURM) sent SIGTERM or
/// SIGINT, which OpenMPI does when another rank has died. Raised at the next wait for a message,
/// so never in the middle of writing a file. By then rank 0's signal handler has already written
/// the message (reported(): see tear_down_signal.hpp and MpiWorld::report_tear_down).
class MpiTornDown : public std::runtime_error {
 public:
  /// what() is `message`, or describe(signal_number) if it is empty.
  MpiTornDown(int signal_number, const std::string& message, bool reported);
  /// True if the signal handler has written what() to stderr (and the log): print it no more.
  bool reported() const { return reported_; }
  /// "the MPI job was torn down (rank 0 received SIGTERM): another rank died, or ...".
  static std::string describe(int signal_number);

 private:
  bool reported_;
};

/// An MPI operation failed (communication errors are returned, not fatal, in felis).
class MpiFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One MPI job, from MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread talks MPI) to
/// MPI_Finalize. One per process. In a job of several ranks it catches SIGTERM and SIGINT
/// (tear_down_signal.hpp): on rank 0 the handler says describe(signal) on stderr, or what
/// report_tear_down() armed, and MpiTornDown follows; a worker lives on for 3 s, then SIGALRM
/// ends it (unless mpirun's SIGKILL comes first).
class MpiWorld {
 public:
  /// Initialises MPI (a process started without mpirun is a job of one rank). Throws
  /// MpiUnavailable without MPI, MpiFailure if initialisation fails.
  MpiWorld();
  /// Rank 0: tells the workers to stop if nobody has (stop_workers), then finalises. After a
  /// tear-down (MpiTornDown) it does not finalise: the other ranks are gone or going.
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0 runs the optimiser and writes every file; the others evaluate.
  bool is_coordinator() const { return rank_ == 0; }

  /// Rank 0: sends every worker rank the stop message (once; later calls do nothing).
  void stop_workers();

  /// Rank 0: what its signal handler writes from now on if the job is torn down:
  /// "felis: error: <describe(signal)><advice>" to stderr and "stopped: ..." appended to `log`.
  void report_tear_down(const std::string& advice, const std::filesystem::path& log);

  /// Rank 0: throws MpiTornDown if SIGTERM or SIGINT has arrived.
  static void throw_if_torn_down();
  /// True once SIGTERM or SIGINT has arrived (on any rank).
  static bool torn_down();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool workers_stopped_ = false;
  bool catches_signals_ = false;
};

}  // namespace felis::optimize
