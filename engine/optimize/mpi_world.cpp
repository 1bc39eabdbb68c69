#include "engine/optimize/mpi_world.hpp"

#include <csignal>
#include <cstring>

#include "engine/optimize/mpi_protocol.hpp"

namespace felis::optimize {

namespace {

volatile std::sig_atomic_t g_tear_down_signal = 0;

extern "C" void note_tear_down(int signal_number) { g_tear_down_signal = signal_number; }

struct sigaction g_previous_term, g_previous_int;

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
  if (is_coordinator()) {
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = note_tear_down;
    sigemptyset(&action.sa_mask);
    sigaction(SIGTERM, &action, &g_previous_term);
    sigaction(SIGINT, &action, &g_previous_int);
  }
}

MpiWorld::~MpiWorld() {
  if (is_coordinator()) {
    sigaction(SIGTERM, &g_previous_term, nullptr);
    sigaction(SIGINT, &g_previous_int, nullptr);
  }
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

bool MpiWorld::torn_down() { return g_tear_down_signal != 0; }

void MpiWorld::throw_if_torn_down() {
  if (g_tear_down_signal != 0) throw MpiTornDown(g_tear_down_signal);
}

}  // namespace felis::optimize
