// The MPI exceptions: compiled with and without MPI (no mpi.h here).
#include <csignal>

#include "engine/optimize/mpi_world.hpp"

namespace felis::optimize {

MpiUnavailable::MpiUnavailable()
    : std::runtime_error(
          "--mpi: this felis was built without MPI (CMake's find_package(MPI COMPONENTS CXX) found "
          "none at configure time): install OpenMPI (scripts/setup.sh: libopenmpi-dev "
          "openmpi-bin), reconfigure and rebuild; or run without --mpi (threads)") {}

MpiTornDown::MpiTornDown(int signal_number, const std::string& message, bool reported)
    : std::runtime_error(message.empty() ? describe(signal_number) : message),
      reported_(reported) {}

std::string MpiTornDown::describe(int signal_number) {
  return std::string("the MPI job was torn down (rank 0 received ") +
         (signal_number == SIGINT ? "SIGINT" : "SIGTERM") +
         "): another rank died, or the job was cancelled or ran out of time";
}

}  // namespace felis::optimize
