#include "tracker/reid/embedding_separation.h"

#include <algorithm>

#include "common/error.h"

namespace ldt::tracker {

void AddPairDistances(const std::vector<std::vector<float>>& embeddings,
                      const std::vector<int>& ids, std::vector<double>* same,
                      std::vector<double>* different) {
  LDT_CHECK(embeddings.size() == ids.size(), embeddings.size()
                                                 << " embeddings, " << ids.size() << " ids");
  for (size_t a = 0; a < embeddings.size(); ++a)
    for (size_t b = a + 1; b < embeddings.size(); ++b) {
      double dot = 0;
      for (size_t k = 0; k < embeddings[a].size(); ++k) dot += embeddings[a][k] * embeddings[b][k];
      (ids[a] == ids[b] ? same : different)->push_back(1.0 - dot);
    }
}

SeparationStats Separation(std::vector<double> same, std::vector<double> diff) {
  SeparationStats s;
  for (double d : same) s.same += d;
  for (double d : diff) s.different += d;
  s.same_pairs = static_cast<long long>(same.size());
  s.different_pairs = static_cast<long long>(diff.size());
  if (!same.empty()) s.same /= same.size();
  if (!diff.empty()) s.different /= diff.size();
  std::sort(same.begin(), same.end());
  std::sort(diff.begin(), diff.end());
  // for each same-id distance: the different-id distances above it win, the equal ones count half
  double wins = 0;
  size_t lo = 0, hi = 0;
  for (double d : same) {
    while (lo < diff.size() && diff[lo] < d) ++lo;
    hi = std::max(hi, lo);
    while (hi < diff.size() && diff[hi] <= d) ++hi;
    wins += (diff.size() - hi) + 0.5 * (hi - lo);
  }
  if (!same.empty() && !diff.empty())
    s.auc = wins / (static_cast<double>(same.size()) * diff.size());
  return s;
}

}  // namespace ldt::tracker
