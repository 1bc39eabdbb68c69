// Non-dominated sorting and the compromise pick, on plain (F1, F2) pairs (both minimised).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace felis::optimize {

using ObjectivePair = std::array<double, 2>;

/// Whether a dominates b: no worse in both objectives and better in at least one.
bool dominates(const ObjectivePair& a, const ObjectivePair& b);

/// Non-domination rank of every point (Deb et al. 2002): 0 = not dominated by any point,
/// 1 = dominated only by rank-0 points, ... Equal points share a rank.
std::vector<std::size_t> nondominated_ranks(const std::vector<ObjectivePair>& f);

/// Indices of the rank-0 points, ordered by F1, then F2, then index.
std::vector<std::size_t> pareto_indices(const std::vector<ObjectivePair>& f);

/// The compromise among `candidates` (indices into f): each objective is normalised to [0, 1]
/// over the candidates (min -> 0, max -> 1; an objective constant over them counts 0), and the
/// point closest (Euclidean) to the ideal point (0, 0) wins; ties go to the earlier candidate.
/// Throws std::invalid_argument for an empty candidate list.
std::size_t compromise_index(const std::vector<ObjectivePair>& f,
                             const std::vector<std::size_t>& candidates);

}  // namespace felis::optimize
