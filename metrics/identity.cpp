#include "metrics/identity.h"

#include <algorithm>

#include <unordered_map>

#include "metrics/sparse_matching.h"

namespace ldt::metrics {
namespace {
constexpr double kThreshold = 0.5;
}  // namespace

IdentityResult EvaluateIdentity(const SequenceData& data) {
  IdentityResult res;
  if (data.num_tracker_dets == 0) {
    res.IDFN = data.num_gt_dets;
    return res;
  }
  if (data.num_gt_dets == 0) {
    res.IDFP = data.num_tracker_dets;
    return res;
  }

  // potential matches of the (gt id, tracker id) pairs that co-occur with IoU >= 0.5, and dets per
  // id
  const long long T = data.num_tracker_ids;
  std::unordered_map<long long, double> potential;  // key gt * T + tracker
  std::vector<double> gt_id_count(data.num_gt_ids, 0.0), tracker_id_count(T, 0.0);
  for (int t = 0; t < data.NumStored(); ++t) {
    const auto& gt_ids = data.gt_ids[t];
    const auto& tr_ids = data.tracker_ids[t];
    for (size_t k = data.overlap_begin[t]; k < data.overlap_begin[t + 1]; ++k) {
      const SequenceData::Overlap& o = data.overlaps[k];
      if (o.iou >= kThreshold) potential[gt_ids[o.gt] * T + tr_ids[o.tracker]] += 1;
    }
    for (int g : gt_ids) gt_id_count[g] += 1;
    for (int k : tr_ids) tracker_id_count[k] += 1;
  }

  // TrackEval minimises IDFN + IDFP over a (G+T)^2 assignment with dummy rows and columns. A
  // matched pair (g, k) costs gt_count(g) + tracker_count(k) - 2 potential(g, k) and an unmatched
  // id its count, so the optimum is sum(counts) - 2 max_matching(sum of potentials): the same IDTP
  // as any optimal dense assignment, found on the sparse graph of co-occurring pairs.
  std::vector<WeightedEdge> edges;
  edges.reserve(potential.size());
  for (const auto& [key, count] : potential)
    edges.push_back({static_cast<int>(key / T), static_cast<int>(key % T), count});
  std::sort(edges.begin(), edges.end(), [](const WeightedEdge& x, const WeightedEdge& y) {
    return x.left != y.left ? x.left < y.left : x.right < y.right;  // deterministic order
  });
  const double idtp = MaxWeightMatching(data.num_gt_ids, data.num_tracker_ids, edges).total_weight;
  double total_gt = 0, total_tracker = 0;
  for (double c : gt_id_count) total_gt += c;
  for (double c : tracker_id_count) total_tracker += c;
  res.IDTP = static_cast<double>(static_cast<long long>(idtp));
  res.IDFN = static_cast<double>(static_cast<long long>(total_gt - idtp));
  res.IDFP = static_cast<double>(static_cast<long long>(total_tracker - idtp));
  ComputeIdentityFinalFields(res);
  return res;
}

void ComputeIdentityFinalFields(IdentityResult& r) {
  r.IDR = r.IDTP / std::max(1.0, r.IDTP + r.IDFN);
  r.IDP = r.IDTP / std::max(1.0, r.IDTP + r.IDFP);
  r.IDF1 = r.IDTP / std::max(1.0, r.IDTP + 0.5 * r.IDFP + 0.5 * r.IDFN);
}

}  // namespace ldt::metrics
