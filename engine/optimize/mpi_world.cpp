#include "engine/optimize/mpi_world.hpp"

#include <csignal>

#include "engine/optimize/mpi_protocol.hpp"
#include "engine/optimize/tear_down_signal.hpp"

namespace felis::optimize {

namespace {

// How long a worker lives on after SIGTERM/SIGINT: longer than mpirun's wait before SIGKILL
// (odls_base_sigkill_timeout, 1 s by default), so that a worker's exit never cuts rank 0's
// time short; under SLURM (scancel, time limit) the workers end this long after the signal.
constexpr unsigned kWorkerGraceSeconds = 3;

}  // namespace

bool mpi_available() { return true; }

MpiWorld::MpiWorld() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) throw MpiFailure("MPI is already initialised: one MpiWorld per process");
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw MpiFailure("MPI_Init_thread failed");
  // Communication errors become exceptions with a message instead of aborting the job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  // A job of one rank evaluates on rank 0's threads and never polls for the signal: it keeps
  // the default action (the checkpoint is whole whenever the process dies).
  if (size_ > 1) {
    catches_signals_ = true;
    if (is_coordinator()) {
      tear_down::install();
      tear_down::arm(MpiTornDown::describe(SIGTERM), MpiTornDown::describe(SIGINT), {});
    } else {
      tear_down::install_worker(kWorkerGraceSeconds);
    }
  }
}

MpiWorld::~MpiWorld() {
  if (catches_signals_) tear_down::uninstall();
  if (torn_down()) return;  // peers are dying: MPI_Finalize could wait for them forever
  try {
    stop_workers();
  } catch (const std::exception&) {
    // A worker is unreachable; finalise anyway.
  }
  MPI_Finalize();
}

void MpiWorld::stop_workers() {
  if (!is_coordinator() || workers_stopped_) return;
  workers_stopped_ = true;
  for (int worker = 1; worker < size_; ++worker)
    mpi_detail::send_doubles({}, worker, mpi_detail::kStop);
}

void MpiWorld::report_tear_down(const std::string& advice, const std::filesystem::path& log) {
  if (!catches_signals_) return;
  tear_down::arm(MpiTornDown::describe(SIGTERM) + advice, MpiTornDown::describe(SIGINT) + advice,
                 log);
}

bool MpiWorld::torn_down() { return tear_down::torn_down(); }

void MpiWorld::throw_if_torn_down() {
  if (tear_down::torn_down())
    throw MpiTornDown(tear_down::signal_number(), tear_down::message(), tear_down::reported());
}

}  // namespace felis::optimize
