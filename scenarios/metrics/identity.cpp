#include "scenarios/metrics/identity.h"

#include <algorithm>

#include "tracker/core/hungarian.h"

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

  // potential matches per (gt id, tracker id) and dets per id
  const int G = data.num_gt_ids, T = data.num_tracker_ids;
  std::vector<double> potential(static_cast<size_t>(G) * T, 0.0);
  std::vector<double> gt_id_count(G, 0.0), tracker_id_count(T, 0.0);
  for (int t = 0; t < data.num_timesteps; ++t) {
    const auto& gt_ids = data.gt_ids[t];
    const auto& tr_ids = data.tracker_ids[t];
    const size_t nt = tr_ids.size();
    const auto& sim = data.similarity[t];
    for (size_t i = 0; i < gt_ids.size(); ++i)
      for (size_t j = 0; j < nt; ++j)
        if (sim[i * nt + j] >= kThreshold) potential[static_cast<size_t>(gt_ids[i]) * T + tr_ids[j]] += 1;
    for (int g : gt_ids) gt_id_count[g] += 1;
    for (int k : tr_ids) tracker_id_count[k] += 1;
  }

  // (G+T) x (G+T) cost: rows gt ids then dummy rows, columns tracker ids then dummy columns
  const int N = G + T;
  std::vector<double> fn(static_cast<size_t>(N) * N, 0.0), fp(static_cast<size_t>(N) * N, 0.0);
  for (int r = G; r < N; ++r)
    for (int c = 0; c < T; ++c) fp[static_cast<size_t>(r) * N + c] = 1e10;
  for (int r = 0; r < G; ++r)
    for (int c = T; c < N; ++c) fn[static_cast<size_t>(r) * N + c] = 1e10;
  for (int g = 0; g < G; ++g) {
    for (int c = 0; c < T; ++c) fn[static_cast<size_t>(g) * N + c] = gt_id_count[g];
    fn[static_cast<size_t>(g) * N + T + g] = gt_id_count[g];
  }
  for (int k = 0; k < T; ++k) {
    for (int r = 0; r < G; ++r) fp[static_cast<size_t>(r) * N + k] = tracker_id_count[k];
    fp[static_cast<size_t>(k + G) * N + k] = tracker_id_count[k];
  }
  for (int g = 0; g < G; ++g) {
    for (int k = 0; k < T; ++k) {
      fn[static_cast<size_t>(g) * N + k] -= potential[static_cast<size_t>(g) * T + k];
      fp[static_cast<size_t>(g) * N + k] -= potential[static_cast<size_t>(g) * T + k];
    }
  }
  std::vector<double> cost(fn.size());
  for (size_t k = 0; k < cost.size(); ++k) cost[k] = fn[k] + fp[k];

  double idfn = 0, idfp = 0;
  for (const auto& [r, c] : tracker::SolveAssignment(cost, N, N)) {
    idfn += fn[static_cast<size_t>(r) * N + c];
    idfp += fp[static_cast<size_t>(r) * N + c];
  }
  double total_gt = 0;
  for (double c : gt_id_count) total_gt += c;
  res.IDFN = static_cast<double>(static_cast<long long>(idfn));
  res.IDFP = static_cast<double>(static_cast<long long>(idfp));
  res.IDTP = static_cast<double>(static_cast<long long>(total_gt - res.IDFN));
  ComputeIdentityFinalFields(res);
  return res;
}

void ComputeIdentityFinalFields(IdentityResult& r) {
  r.IDR = r.IDTP / std::max(1.0, r.IDTP + r.IDFN);
  r.IDP = r.IDTP / std::max(1.0, r.IDTP + r.IDFP);
  r.IDF1 = r.IDTP / std::max(1.0, r.IDTP + 0.5 * r.IDFP + 0.5 * r.IDFN);
}

}  // namespace ldt::metrics
