#pragma once
// How well appearance embeddings separate identities: cosine distances of same-identity and
// different-identity pairs, and the pair AUC (what `ldtrack train-reid --check` reports).
#include <vector>

namespace ldt::tracker {

/// Separation of one set of pairs.
struct SeparationStats {
  double same = 0, different = 0;  // mean cosine distance of same-id and different-id pairs
  double auc = 0;                  // P(d_same < d_different) over all pairs (ties count half)
  long long same_pairs = 0, different_pairs = 0;
};

/// Appends the cosine distance 1 - a.b of every pair of `embeddings` (unit length, equal sizes) to
/// `same` when their `ids` agree, else to `different`.
void AddPairDistances(const std::vector<std::vector<float>>& embeddings,
                      const std::vector<int>& ids, std::vector<double>* same,
                      std::vector<double>* different);

/// Means and pair AUC of the distances (AUC 0 when either side is empty); O(n log n).
SeparationStats Separation(std::vector<double> same, std::vector<double> different);

}  // namespace ldt::tracker
