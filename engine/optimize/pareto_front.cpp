#include "engine/optimize/pareto_front.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace felis::optimize {

bool dominates(const ObjectivePair& a, const ObjectivePair& b) {
  return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
}

std::vector<std::size_t> nondominated_ranks(const std::vector<ObjectivePair>& f) {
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

std::vector<std::size_t> pareto_indices(const std::vector<ObjectivePair>& f) {
  const std::vector<std::size_t> rank = nondominated_ranks(f);
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (rank[i] == 0) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(f[a][0], f[a][1], a) < std::tie(f[b][0], f[b][1], b);
  });
  return front;
}

std::size_t compromise_index(const std::vector<ObjectivePair>& f,
                             const std::vector<std::size_t>& candidates) {
  if (candidates.empty()) throw std::invalid_argument("compromise_index: no candidates");
  ObjectivePair low{f[candidates[0]]}, high{f[candidates[0]]};
  for (std::size_t i : candidates) {
    for (std::size_t k = 0; k < 2; ++k) {
      low[k] = std::min(low[k], f[i][k]);
      high[k] = std::max(high[k], f[i][k]);
    }
  }
  std::size_t best = candidates[0];
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i : candidates) {
    double squared = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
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
