#include "metrics/hota.h"

// EvaluateHota follows TrackEval's HOTA.eval_sequence step by step (two passes over the
// timesteps, the global alignment, the per-alpha counts) and is kept as one function on purpose:
// reading it side by side with hota.py is how its equality with TrackEval is checked.

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "metrics/frame_assignment.h"

namespace ldt::metrics {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// numpy's pairwise summation (as np.sum along a contiguous axis)
double PairwiseSum(const double* a, size_t n, size_t stride) {
  if (n < 8) {
    double s = 0.0;
    for (size_t i = 0; i < n; ++i) s += a[i * stride];
    return s;
  }
  if (n <= 128) {
    double r[8];
    for (int k = 0; k < 8; ++k) r[k] = a[k * stride];
    size_t i = 8;
    for (; i < n - (n % 8); i += 8)
      for (int k = 0; k < 8; ++k) r[k] += a[(i + k) * stride];
    double s = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) s += a[i * stride];
    return s;
  }
  size_t n2 = n / 2;
  n2 -= n2 % 8;
  return PairwiseSum(a, n2, stride) + PairwiseSum(a + n2 * stride, n - n2, stride);
}

// state of one (gt id, tracker id) pair that ever overlapped
struct PairState {
  long long key = 0;                      // gt * num_tracker_ids + tracker
  double potential = 0.0;                 // sum of normalised similarities
  double alignment = 0.0;                 // global alignment score
  std::array<int, kNumAlphas> matches{};  // matched timesteps per alpha
};

}  // namespace

const AlphaArray& HotaAlphas() {
  static const AlphaArray alphas = [] {
    AlphaArray a{};
    const double start = 0.05, step = (0.05 + 0.05) - 0.05;
    for (int k = 0; k < kNumAlphas; ++k) a[k] = start + k * step;
    return a;
  }();
  return alphas;
}

double AlphaMean(const AlphaArray& v) {
  return PairwiseSum(v.data(), v.size(), 1) / kNumAlphas;
}

HotaResult EvaluateHota(const SequenceData& data) {
  HotaResult res;
  if (data.num_tracker_dets == 0) {
    res.HOTA_FN.fill(data.num_gt_dets);
    res.LocA.fill(1.0);
    res.LocA0 = 1.0;
    return res;
  }
  if (data.num_gt_dets == 0) {
    res.HOTA_FP.fill(data.num_tracker_dets);
    res.LocA.fill(1.0);
    res.LocA0 = 1.0;
    return res;
  }
  const AlphaArray& alphas = HotaAlphas();
  const long long T = data.num_tracker_ids;
  // the pairs that overlap in some frame, and for each overlapping cell (in frame, row-major
  // order) its pair: pass 2 reads them back in the same order instead of hashing again
  std::vector<PairState> pairs;
  std::unordered_map<long long, int> pair_index;  // key -> index into pairs
  pair_index.reserve(static_cast<size_t>(data.num_gt_ids) * 4 + 16);
  std::vector<int> cell_pairs;
  std::vector<double> gt_id_count(data.num_gt_ids, 0.0), tracker_id_count(T, 0.0);

  // pass 1: potential matches, normalised by the per-timestep similarity sums
  std::vector<double> col_sum, row_sum, sim;
  for (int t = 0; t < data.NumStored(); ++t) {
    const auto& gt_ids = data.gt_ids[t];
    const auto& tr_ids = data.tracker_ids[t];
    const size_t ng = gt_ids.size(), nt = tr_ids.size();
    if (ng > 0 && nt > 0) {
      DenseSimilarity(data, t, &sim);
      col_sum.assign(nt, 0.0);
      row_sum.assign(ng, 0.0);
      for (size_t i = 0; i < ng; ++i)
        for (size_t j = 0; j < nt; ++j) col_sum[j] += sim[i * nt + j];
      for (size_t i = 0; i < ng; ++i) row_sum[i] = PairwiseSum(&sim[i * nt], nt, 1);
      for (size_t i = 0; i < ng; ++i) {
        for (size_t j = 0; j < nt; ++j) {
          const double s = sim[i * nt + j];
          if (!(s > 0.0)) continue;
          const double denom = col_sum[j] + row_sum[i] - s;
          const double sim_iou = denom > 0.0 + kEps ? s / denom : 0.0;
          const long long key = gt_ids[i] * T + tr_ids[j];
          const auto [it, inserted] = pair_index.emplace(key, static_cast<int>(pairs.size()));
          if (inserted) pairs.push_back(PairState{key});
          pairs[it->second].potential += sim_iou;
          cell_pairs.push_back(it->second);
        }
      }
    }
    for (int g : gt_ids) gt_id_count[g] += 1;
    for (int k : tr_ids) tracker_id_count[k] += 1;
  }
  pair_index = {};

  // global alignment (Jaccard) score between ids
  for (PairState& p : pairs) {
    const long long g = p.key / T, k = p.key % T;
    p.alignment = p.potential / (gt_id_count[g] + tracker_id_count[k] - p.potential);
  }

  // pass 2: per-timestep matching on alignment * similarity, counted per alpha
  std::vector<double> neg_score;
  std::vector<int> cell;
  size_t next_cell = 0;
  for (int t = 0; t < data.NumStored(); ++t) {
    const auto& gt_ids = data.gt_ids[t];
    const auto& tr_ids = data.tracker_ids[t];
    const int ng = static_cast<int>(gt_ids.size()), nt = static_cast<int>(tr_ids.size());
    if (ng == 0) {
      for (auto& fp : res.HOTA_FP) fp += nt;
      continue;
    }
    if (nt == 0) {
      for (auto& fn : res.HOTA_FN) fn += ng;
      continue;
    }
    DenseSimilarity(data, t, &sim);
    neg_score.assign(sim.size(), -0.0);
    cell.assign(sim.size(), -1);
    for (size_t c = 0; c < sim.size(); ++c) {
      if (!(sim[c] > 0.0)) continue;
      const int p = cell_pairs[next_cell++];
      cell[c] = p;
      neg_score[c] = -(pairs[p].alignment * sim[c]);
    }
    // pairs assigned at zero gain have no overlap (sim 0): they never count as matches
    const auto assignment = AssignGainfulPairs(neg_score, ng, nt);
    for (int a = 0; a < kNumAlphas; ++a) {
      int num_matches = 0;
      double loc_sum = 0.0;
      for (const auto& [i, j] : assignment) {
        const size_t c = static_cast<size_t>(i) * nt + j;
        if (sim[c] >= alphas[a] - kEps) {
          ++num_matches;
          loc_sum += sim[c];
          pairs[cell[c]].matches[a] += 1;
        }
      }
      res.HOTA_TP[a] += num_matches;
      res.HOTA_FN[a] += ng - num_matches;
      res.HOTA_FP[a] += nt - num_matches;
      if (num_matches > 0) res.LocA[a] += loc_sum;
    }
  }

  // association scores per alpha, summed over id pairs in row-major (gt, tracker) order
  std::sort(pairs.begin(), pairs.end(),
            [](const PairState& x, const PairState& y) { return x.key < y.key; });
  for (int a = 0; a < kNumAlphas; ++a) {
    double ass_a = 0, ass_re = 0, ass_pr = 0;
    for (const PairState& p : pairs) {
      const double m = p.matches[a];
      if (m == 0.0) continue;
      const double gc = gt_id_count[p.key / T], tc = tracker_id_count[p.key % T];
      ass_a += m * (m / std::max(1.0, gc + tc - m));
      ass_re += m * (m / std::max(1.0, gc));
      ass_pr += m * (m / std::max(1.0, tc));
    }
    const double tp = std::max(1.0, res.HOTA_TP[a]);
    res.AssA[a] = ass_a / tp;
    res.AssRe[a] = ass_re / tp;
    res.AssPr[a] = ass_pr / tp;
  }
  for (int a = 0; a < kNumAlphas; ++a)
    res.LocA[a] = std::max(1e-10, res.LocA[a]) / std::max(1e-10, res.HOTA_TP[a]);
  ComputeHotaFinalFields(res);
  return res;
}

void ComputeHotaFinalFields(HotaResult& r) {
  for (int a = 0; a < kNumAlphas; ++a) {
    r.DetRe[a] = r.HOTA_TP[a] / std::max(1.0, r.HOTA_TP[a] + r.HOTA_FN[a]);
    r.DetPr[a] = r.HOTA_TP[a] / std::max(1.0, r.HOTA_TP[a] + r.HOTA_FP[a]);
    r.DetA[a] = r.HOTA_TP[a] / std::max(1.0, r.HOTA_TP[a] + r.HOTA_FN[a] + r.HOTA_FP[a]);
    r.HOTA[a] = std::sqrt(r.DetA[a] * r.AssA[a]);
    r.OWTA[a] = std::sqrt(r.DetRe[a] * r.AssA[a]);
  }
  r.HOTA0 = r.HOTA[0];
  r.LocA0 = r.LocA[0];
  r.HOTALocA0 = r.HOTA0 * r.LocA0;
}

}  // namespace ldt::metrics
