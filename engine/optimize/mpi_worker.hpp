// The worker ranks of `felis optimize --mpi` (rank >= 1): evaluate the individuals rank 0 sends,
// one at a time per thread, and send each result back with its index, until rank 0 says stop.
// No mpi.h here.
#pragma once

#include <string>

#include "engine/optimize/mpi_world.hpp"
#include "engine/optimize/objective.hpp"

namespace felis::optimize {

/// Serves evaluations on a worker rank until rank 0 sends stop (MpiWorld::stop_workers), then
/// returns. `threads` (>= 1, 0 counts as 1) evaluations run at once on this rank; rank 0 keeps
/// that many jobs in flight here. `objective` (thread-safe, as for the thread evaluator) must be
/// the same problem as rank 0's, built from the same files. If this rank cannot evaluate (its
/// objective could not be built: `objective` null, `failure` says why), it tells rank 0, which
/// ends the run with that message, and waits for stop. Throws MpiFailure on communication errors.
void serve_evaluations(MpiWorld& world, const Objective* objective, unsigned threads,
                       const std::string& failure);

}  // namespace felis::optimize
