// Non-dominated sorting and the compromise pick, on plain objective vectors (all minimised).
#pragma once

#include <cstddef>
#include <vector>

namespace felis::optimize {

/// One point's objectives; every point of a call has the same number of them.
using ObjectiveVector = std::vector<double>;

/// Whether a dominates b: no worse in every objective and better in at least one.
bool dominates(const ObjectiveVector& a, const ObjectiveVector& b);

/// Non-domination rank of every point (Deb et al. 2002): 0 = not dominated by any point,
/// 1 = dominated only by rank-0 points, ... Equal points share a rank.
std::vector<std::size_t> nondominated_ranks(const std::vector<ObjectiveVector>& f);

/// Indices of the rank-0 points, ordered lexicographically by their objectives, then by index.
std::vector<std::size_t> pareto_indices(const std::vector<ObjectiveVector>& f);

/// The compromise among `candidates` (indices into f): each objective is normalised to [0, 1]
/// over the candidates (min -> 0, max -> 1; an objective constant over them counts 0), and the
/// point closest (Euclidean) to the ideal point (0, ..., 0) wins; ties go to the earlier candidate.
/// Throws std::invalid_argument for an empty candidate list.
std::size_t compromise_index(const std::vector<ObjectiveVector>& f,
                             const std::vector<std::size_t>& candidates);

}  // namespace felis::optimize
