#include "engine/optimize/pareto_front.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace felis::optimize {

bool dominates(const ObjectiveVector& a, const ObjectiveVector& b) {
  bool better_somewhere = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k]) return false;
    if (a[k] < b[k]) better_somewhere = true;
  }
  return better_somewhere;
}

std::vector<std::size_t> nondominated_ranks(const std::vector<ObjectiveVector>& f) {
  const std::size_t n = f.size();
  std::vector<std::size_t> dominated_by_count(n, 0);
  std::vector<std::vector<std::size_t>> dominated_set(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j && dominates(f[i], f[j])) {
        dominated_set[i].push_back(j);
        ++dominated_by_count[j];
      }
    }
  }
  std::vector<std::size_t> rank(n, 0);
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i) {
    if (dominated_by_count[i] == 0) current.push_back(i);
  }
  for (std::size_t level = 0; !current.empty(); ++level) {
    std::vector<std::size_t> next;
    for (std::size_t i : current) {
      rank[i] = level;
      for (std::size_t j : dominated_set[i]) {
        if (--dominated_by_count[j] == 0) next.push_back(j);
      }
    }
    current = std::move(next);
  }
  return rank;
}

std::vector<std::size_t> pareto_indices(const std::vector<ObjectiveVector>& f) {
  const std::vector<std::size_t> rank = nondominated_ranks(f);
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (rank[i] == 0) front.push_back(i);
  }
  std::sort(front.begin(), front.end(),
            [&](std::size_t a, std::size_t b) { return std::tie(f[a], a) < std::tie(f[b], b); });
  return front;
}

std::size_t compromise_index(const std::vector<ObjectiveVector>& f,
                             const std::vector<std::size_t>& candidates) {
  if (candidates.empty()) throw std::invalid_argument("compromise_index: no candidates");
  ObjectiveVector low{f[candidates[0]]}, high{f[candidates[0]]};
  const std::size_t objectives = low.size();
  for (std::size_t i : candidates) {
    for (std::size_t k = 0; k < objectives; ++k) {
      low[k] = std::min(low[k], f[i][k]);
      high[k] = std::max(high[k], f[i][k]);
    }
  }
  std::size_t best = candidates[0];
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i : candidates) {
    double squared = 0.0;
    for (std::size_t k = 0; k < objectives; ++k) {
      const double span = high[k] - low[k];
      const double normalised = span > 0.0 ? (f[i][k] - low[k]) / span : 0.0;
      squared += normalised * normalised;
    }
    if (squared < best_distance) {
      best_distance = squared;
      best = i;
    }
  }
  return best;
}

}  // namespace felis::optimize
