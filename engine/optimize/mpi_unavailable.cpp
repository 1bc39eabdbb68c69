// `felis optimize --mpi` in a build without MPI (CMake did not find it): every entry point says
// so (MpiUnavailable). Compiled instead of mpi_world.cpp, mpi_protocol.cpp, mpi_worker.cpp and
// mpi_batch_evaluator.cpp.
#include "engine/optimize/mpi_batch_evaluator.hpp"
#include "engine/optimize/mpi_worker.hpp"
#include "engine/optimize/mpi_world.hpp"

namespace felis::optimize {

bool mpi_available() { return false; }

MpiWorld::MpiWorld() { throw MpiUnavailable(); }
MpiWorld::~MpiWorld() = default;
void MpiWorld::stop_workers() {}
void MpiWorld::report_tear_down(const std::string&, const std::filesystem::path&) {}
bool MpiWorld::torn_down() { return false; }
void MpiWorld::throw_if_torn_down() {}

void serve_evaluations(MpiWorld&, const Objective*, unsigned, const std::string&) {
  throw MpiUnavailable();
}

MpiBatchEvaluator::MpiBatchEvaluator(MpiWorld& world, std::size_t dimension)
    : world_(world), dimension_(dimension) {
  throw MpiUnavailable();
}
MpiBatchEvaluator::~MpiBatchEvaluator() = default;
void MpiBatchEvaluator::evaluate(const Objective&, const std::vector<std::vector<double>>&,
                                 const ResultSink&) {
  throw MpiUnavailable();
}
std::string MpiBatchEvaluator::description() const { return "MPI unavailable"; }

}  // namespace felis::optimize
