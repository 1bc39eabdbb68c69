#include "engine/optimize/mpi_worker.hpp"

#include <array>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/optimize/mpi_protocol.hpp"

namespace felis::optimize {

namespace {

using namespace mpi_detail;

struct Job {
  double index = 0.0;
  std::vector<double> x;
};

// What a finished job sends back: kResult {index, values...} or kFailure "<index> <what>".
struct Outcome {
  int tag = kResult;
  std::vector<double> result;
  std::string failure;
};

// `threads` evaluation threads fed by the MPI (main) thread: jobs in, outcomes out.
class EvaluationPool {
 public:
  EvaluationPool(const Objective& objective, unsigned threads) : objective_(objective) {
    for (unsigned t = 0; t < threads; ++t) threads_.emplace_back([this] { work(); });
  }
  ~EvaluationPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
      jobs_.clear();  // not started: rank 0 has stopped caring
    }
    job_ready_.notify_all();
    for (std::thread& thread : threads_) thread.join();  // running jobs finish
  }

  void push(Job job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    job_ready_.notify_one();
  }

  /// Waits until an outcome is ready or `timeout` has passed.
  void wait_for_outcome(std::chrono::microseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    outcome_ready_.wait_for(lock, timeout, [this] { return !outcomes_.empty(); });
  }

  std::vector<Outcome> take_outcomes() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Outcome> taken(std::make_move_iterator(outcomes_.begin()),
                               std::make_move_iterator(outcomes_.end()));
    outcomes_.clear();
    return taken;
  }

 private:
  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        job_ready_.wait(lock, [this] { return closing_ || !jobs_.empty(); });
        if (closing_) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      Outcome outcome;
      try {
        const Evaluation values = objective_.evaluate(job.x);
        outcome.result.reserve(values.size() + 1);
        outcome.result.push_back(job.index);
        outcome.result.insert(outcome.result.end(), values.begin(), values.end());
      } catch (const std::exception& e) {
        outcome.tag = kFailure;
        outcome.failure = std::to_string(static_cast<long long>(job.index)) + " " + e.what();
      } catch (...) {
        outcome.tag = kFailure;
        outcome.failure = std::to_string(static_cast<long long>(job.index)) + " unknown exception";
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        outcomes_.push_back(std::move(outcome));
      }
      outcome_ready_.notify_one();
    }
  }

  const Objective& objective_;
  std::mutex mutex_;
  std::condition_variable job_ready_, outcome_ready_;
  std::deque<Job> jobs_;
  std::deque<Outcome> outcomes_;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

// Discards everything until stop (a rank that cannot evaluate).
void wait_for_stop() {
  for (;;) {
    const Envelope envelope = wait_for_message(0, false);
    receive_doubles(envelope);
    if (envelope.tag == kStop) return;
  }
}

}  // namespace

void serve_evaluations(MpiWorld& world, const Objective* objective, unsigned threads,
                       const std::string& failure) {
  if (world.is_coordinator()) throw MpiFailure("serve_evaluations: rank 0 does not serve");
  if (objective == nullptr) {
    send_text(failure.empty() ? std::string("no objective") : failure, 0, kHelloFailure);
    wait_for_stop();
    return;
  }
  threads = threads == 0 ? 1 : threads;
  const std::size_t dimension = objective->dimension();
  send_doubles({static_cast<double>(threads), static_cast<double>(dimension)}, 0, kHello);

  EvaluationPool pool(*objective, threads);
  PollBackoff backoff;
  std::size_t running = 0;  // jobs received, outcome not yet sent
  for (;;) {
    bool active = false;
    Envelope envelope;
    if (poll_message(0, envelope)) {
      active = true;
      std::vector<double> message = receive_doubles(envelope);
      if (envelope.tag == kStop) break;
      if (envelope.tag == kJob && message.size() == dimension + 1) {
        pool.push(Job{message.front(), std::vector<double>(message.begin() + 1, message.end())});
        ++running;
      } else {
        send_text("-1 rank " + std::to_string(world.rank()) + " got a malformed message (tag " +
                      std::to_string(envelope.tag) + ", " + std::to_string(message.size()) +
                      " numbers)",
                  0, kFailure);
      }
    }
    for (const Outcome& outcome : pool.take_outcomes()) {
      active = true;
      --running;
      if (outcome.tag == kResult)
        send_doubles(outcome.result, 0, kResult);
      else
        send_text(outcome.failure, 0, kFailure);
    }
    if (active) {
      backoff.active();
    } else if (running > 0) {
      // Evaluating: wake as soon as an outcome is ready (or to look for messages meanwhile).
      const std::chrono::microseconds wait = backoff.next_wait();
      if (wait.count() == 0)
        std::this_thread::yield();
      else
        pool.wait_for_outcome(wait);
    } else {
      backoff.idle();
    }
  }
}

}  // namespace felis::optimize
