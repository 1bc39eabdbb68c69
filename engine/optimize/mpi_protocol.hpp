// Internal to engine/optimize's MPI files (the only header of felis that includes mpi.h): the
// messages between rank 0 (the coordinator) and the worker ranks, and the polling wait.
//
//   worker -> 0   kHello         double[2]  {threads, dimension}    once, at start
//   worker -> 0   kHelloFailure  char[]     why it cannot evaluate  once, instead of kHello
//   0 -> worker   kJob           double[1+n] {index, x_1..x_n}
//   worker -> 0   kResult        double[3]  {index, F1, F2}
//   worker -> 0   kFailure       char[]     "<index> <what()>"      the objective threw
//   0 -> worker   kStop          empty                               end of the job
//
// Indices travel as doubles (exact below 2^53); x and F travel as MPI_DOUBLE, bit for bit.
#pragma once

#define OMPI_SKIP_MPICXX 1  // the C API only: no deprecated C++ bindings
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <string>
#include <vector>

namespace felis::optimize::mpi_detail {

enum Tag : int {
  kHello = 11,
  kHelloFailure = 12,
  kJob = 13,
  kResult = 14,
  kFailure = 15,
  kStop = 16,
};

/// Throws MpiFailure("<what>: <MPI's error string>") unless code is MPI_SUCCESS.
void check(int code, const char* what);

/// A message that has arrived (probed, not yet received).
struct Envelope {
  int source = 0;  ///< Sending rank.
  int tag = 0;     ///< One of Tag.
};

/// Waits for the next message from `source` (or MPI_ANY_SOURCE) by polling MPI_Iprobe, sleeping
/// between polls as PollBackoff says. With `watch_signals`, throws MpiTornDown as
/// soon as SIGTERM/SIGINT has arrived.
Envelope wait_for_message(int source, bool watch_signals);
/// The message probed as `envelope`, if it is there now (no wait).
bool poll_message(int source, Envelope& envelope);

/// Receives the probed message as doubles / as text.
std::vector<double> receive_doubles(const Envelope& envelope);
std::string receive_text(const Envelope& envelope);

void send_doubles(const std::vector<double>& values, int destination, int tag);
void send_text(const std::string& text, int destination, int tag);

/// How long to wait between polls. Right after activity (a message in or out) it spins: the
/// reply to a message usually comes within microseconds, and sleeping costs at least ~0.1 ms on a
/// VM (timer granularity), which would dominate a cheap evaluation's round trip. After 0.3 ms of
/// quiet it sleeps, 50 us doubling to 1 ms, so that an idle rank leaves its core to the others
/// (OpenMPI's own blocking receive spins at 100 % CPU).
class PollBackoff {
 public:
  /// The wait before the next poll: zero while spinning (callers then just yield).
  std::chrono::microseconds next_wait();
  /// next_wait(), then yields or sleeps that long.
  void idle();
  /// A message went in or out: spin again.
  void active();

 private:
  std::chrono::steady_clock::time_point last_active_ = std::chrono::steady_clock::now();
  long sleep_us_ = kShortest;
  static constexpr long kShortest = 50, kLongest = 1000, kSpinUs = 300;
};

}  // namespace felis::optimize::mpi_detail
