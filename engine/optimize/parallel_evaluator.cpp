#include "engine/optimize/parallel_evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace felis::optimize {

unsigned default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

ParallelEvaluator::ParallelEvaluator(unsigned threads)
    : threads_(threads == 0 ? default_thread_count() : threads) {}

void ParallelEvaluator::run(std::size_t count, const std::function<void(std::size_t)>& job) const {
  std::atomic<std::size_t> next_index{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::size_t first_error_index = count;
  std::exception_ptr first_error;

  auto worker = [&]() {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = next_index.fetch_add(1);
      if (i >= count) return;
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (i < first_error_index) {
          first_error_index = i;
          first_error = std::current_exception();
        }
        failed.store(true);
      }
    }
  };

  const std::size_t helpers =
      std::min<std::size_t>(threads_, count) > 0 ? std::min<std::size_t>(threads_, count) - 1 : 0;
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace felis::optimize
