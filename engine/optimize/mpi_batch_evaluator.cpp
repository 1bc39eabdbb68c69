#include "engine/optimize/mpi_batch_evaluator.hpp"

#include <array>
#include <chrono>
#include <cstdlib>
#include <map>
#include <numeric>
#include <stdexcept>

#include "engine/optimize/mpi_protocol.hpp"

namespace felis::optimize {

using namespace mpi_detail;

MpiBatchEvaluator::MpiBatchEvaluator(MpiWorld& world, std::size_t dimension)
    : world_(world), dimension_(dimension) {
  if (!world.is_coordinator()) throw std::invalid_argument("MpiBatchEvaluator runs on rank 0");
  if (world.size() < 2) throw std::invalid_argument("MpiBatchEvaluator needs worker ranks");
  const std::size_t ranks = static_cast<std::size_t>(world.size());
  capacity_.assign(ranks, 0);
  evaluations_.assign(ranks, 0);
  std::map<int, std::string> failures;
  for (int greeted = 1; greeted < world.size(); ++greeted) {
    const Envelope envelope = wait_for_message(MPI_ANY_SOURCE, true);
    if (envelope.tag == kHelloFailure) {
      failures[envelope.source] = receive_text(envelope);
      continue;
    }
    const std::vector<double> hello = receive_doubles(envelope);
    if (envelope.tag != kHello || hello.size() != 2) {
      failures[envelope.source] =
          "sent an unexpected first message (tag " + std::to_string(envelope.tag) + ")";
    } else if (static_cast<std::size_t>(hello[1]) != dimension) {
      failures[envelope.source] = "its problem has " +
                                  std::to_string(static_cast<std::size_t>(hello[1])) +
                                  " variables, rank 0's has " + std::to_string(dimension) +
                                  " (different files on the nodes?)";
    } else {
      capacity_[static_cast<std::size_t>(envelope.source)] = static_cast<unsigned>(hello[0]);
    }
  }
  if (!failures.empty()) {
    const auto& [rank, why] = *failures.begin();
    throw std::runtime_error("rank " + std::to_string(rank) + " cannot evaluate: " + why);
  }
}

MpiBatchEvaluator::~MpiBatchEvaluator() {
  try {
    if (!MpiWorld::torn_down()) world_.stop_workers();
  } catch (const std::exception&) {
    // The world's destructor tries no more; the job is ending anyway.
  }
}

std::string MpiBatchEvaluator::description() const {
  const unsigned workers = static_cast<unsigned>(capacity_.size() - 1);
  const unsigned total = std::accumulate(capacity_.begin(), capacity_.end(), 0u);
  const bool uniform = total == workers * capacity_.back();
  return "MPI: " + std::to_string(workers) + " worker rank" + (workers == 1 ? "" : "s") + " x " +
         (uniform
              ? std::to_string(capacity_.back()) + " thread" + (capacity_.back() == 1 ? "" : "s")
              : std::string("threads, ") + std::to_string(total) + " threads in all");
}

void MpiBatchEvaluator::evaluate(const Objective&, const std::vector<std::vector<double>>& xs,
                                 const ResultSink& done) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t count = xs.size();
  std::vector<unsigned> in_flight(capacity_.size(), 0);
  std::size_t next = 0, outstanding = 0;
  std::map<std::size_t, std::string> failures;  // by index: the lowest is reported

  auto feed = [&](int rank) {
    const std::size_t r = static_cast<std::size_t>(rank);
    while (in_flight[r] < capacity_[r] && next < count && failures.empty()) {
      if (xs[next].size() != dimension_)
        throw std::invalid_argument("MpiBatchEvaluator: x of the wrong dimension");
      std::vector<double> job;
      job.reserve(dimension_ + 1);
      job.push_back(static_cast<double>(next));
      job.insert(job.end(), xs[next].begin(), xs[next].end());
      send_doubles(job, rank, kJob);
      ++in_flight[r];
      ++outstanding;
      ++next;
    }
  };
  for (int rank = 1; rank < world_.size(); ++rank) feed(rank);

  while (outstanding > 0) {
    const Envelope envelope = wait_for_message(MPI_ANY_SOURCE, true);
    const std::size_t r = static_cast<std::size_t>(envelope.source);
    if (envelope.tag == kResult) {
      const std::vector<double> result = receive_doubles(envelope);
      const std::size_t index = static_cast<std::size_t>(result.at(0));
      if (result.size() < 2 || index >= count)
        throw MpiFailure("rank " + std::to_string(r) + " sent a malformed result");
      --in_flight[r];
      --outstanding;
      ++evaluations_[r];
      feed(envelope.source);  // first: the rank works while done() writes the journal
      done(index, Evaluation(result.begin() + 1, result.end()));
    } else if (envelope.tag == kFailure) {
      const std::string text = receive_text(envelope);
      char* end = nullptr;
      const long long index = std::strtoll(text.c_str(), &end, 10);
      const std::string what = *end == ' ' ? std::string(end + 1) : text;
      if (index < 0) throw MpiFailure("rank " + std::to_string(r) + ": " + what);
      --in_flight[r];
      --outstanding;
      failures[static_cast<std::size_t>(index)] =
          "rank " + std::to_string(r) + ": individual " + std::to_string(index) + ": " + what;
    } else {
      receive_text(envelope);
      throw MpiFailure("rank " + std::to_string(r) + " sent an unexpected message (tag " +
                       std::to_string(envelope.tag) + ")");
    }
  }
  ++batches_;
  batch_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!failures.empty()) throw std::runtime_error(failures.begin()->second);
}

}  // namespace felis::optimize
