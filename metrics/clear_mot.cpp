#include "metrics/clear_mot.h"

// EvaluateClear follows TrackEval's CLEAR.eval_sequence step by step and is kept as one function
// on purpose: reading it side by side with clear.py is how its equality with TrackEval is checked.

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/frame_assignment.h"

namespace ldt::metrics {
namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kThreshold = 0.5;
}  // namespace

ClearResult EvaluateClear(const SequenceData& data, ClearDetail* detail) {
  ClearResult res;
  if (detail) {
    detail->matched_tracker.assign(data.NumStored(), {});
    detail->matched_iou.assign(data.NumStored(), {});
    detail->is_switch.assign(data.NumStored(), {});
    for (int t = 0; t < data.NumStored(); ++t) {
      const size_t n = data.gt_ids[t].size();
      detail->matched_tracker[t].assign(n, -1);
      detail->matched_iou[t].assign(n, 0.0);
      detail->is_switch[t].assign(n, 0);
    }
  }
  // quick results for an empty tracker or an empty ground truth (no final fields, as TrackEval)
  if (data.num_tracker_dets == 0) {
    res.CLR_FN = data.num_gt_dets;
    res.ML = data.num_gt_ids;
    res.MLR = 1.0;
    return res;
  }
  if (data.num_gt_dets == 0) {
    res.CLR_FP = data.num_tracker_dets;
    res.MLR = 1.0;
    return res;
  }

  const int num_gt_ids = data.num_gt_ids;
  std::vector<double> gt_id_count(num_gt_ids, 0), gt_matched_count(num_gt_ids, 0),
      gt_frag_count(num_gt_ids, 0);
  // -1 plays numpy's NaN: last matched tracker id (for IDSW) and the previous timestep's (for
  // matching)
  std::vector<int> prev_tracker_id(num_gt_ids, -1), prev_timestep_tracker_id(num_gt_ids, -1);
  std::vector<char> not_previously_tracked(num_gt_ids);

  std::vector<double> neg_score, sim;
  for (int t = 0; t < data.NumStored(); ++t) {
    const auto& gt_ids = data.gt_ids[t];
    const auto& tr_ids = data.tracker_ids[t];
    const int ng = static_cast<int>(gt_ids.size()), nt = static_cast<int>(tr_ids.size());
    // timesteps without gt or without tracker dets
    if (ng == 0) {
      res.CLR_FP += nt;
      continue;
    }
    if (nt == 0) {
      res.CLR_FN += ng;
      for (int g : gt_ids) gt_id_count[g] += 1;
      continue;
    }

    // score: continue the previous timestep's matches first, then maximise IoU
    DenseSimilarity(data, t, &sim);
    neg_score.assign(sim.size(), 0.0);
    for (int i = 0; i < ng; ++i) {
      for (int j = 0; j < nt; ++j) {
        const double s = sim[i * nt + j];
        double score = (prev_timestep_tracker_id[gt_ids[i]] == tr_ids[j] ? 1000.0 : 0.0) + s;
        if (s < kThreshold - kEps) score = 0.0;
        neg_score[i * nt + j] = -score;
      }
    }
    std::vector<std::pair<int, int>> matches;
    for (const auto& [i, j] : AssignGainfulPairs(neg_score, ng, nt))
      if (-neg_score[static_cast<size_t>(i) * nt + j] > 0.0 + kEps) matches.emplace_back(i, j);

    // ID switches against the last matched id, however long ago
    for (const auto& [i, j] : matches) {
      const int g = gt_ids[i];
      const bool idsw = prev_tracker_id[g] != -1 && prev_tracker_id[g] != tr_ids[j];
      if (idsw) res.IDSW += 1;
      if (detail) {
        detail->matched_tracker[t][i] = tr_ids[j];
        detail->matched_iou[t][i] = sim[i * nt + j];
        detail->is_switch[t][i] = idsw ? 1 : 0;
      }
    }

    // counters for MT/PT/ML/Frag and the ids for the next timestep
    for (int g : gt_ids) gt_id_count[g] += 1;
    for (const auto& m : matches) gt_matched_count[gt_ids[m.first]] += 1;
    for (int g = 0; g < num_gt_ids; ++g)
      not_previously_tracked[g] = prev_timestep_tracker_id[g] == -1;
    for (const auto& [i, j] : matches) prev_tracker_id[gt_ids[i]] = tr_ids[j];
    std::fill(prev_timestep_tracker_id.begin(), prev_timestep_tracker_id.end(), -1);
    for (const auto& [i, j] : matches) prev_timestep_tracker_id[gt_ids[i]] = tr_ids[j];
    for (int g = 0; g < num_gt_ids; ++g)
      if (not_previously_tracked[g] && prev_timestep_tracker_id[g] != -1) gt_frag_count[g] += 1;

    // basic statistics (per-timestep sum first, as Python's sum over the matched similarities)
    const int num_matches = static_cast<int>(matches.size());
    res.CLR_TP += num_matches;
    res.CLR_FN += ng - num_matches;
    res.CLR_FP += nt - num_matches;
    if (num_matches > 0) {
      double frame_sum = 0.0;
      for (const auto& [i, j] : matches) frame_sum += sim[i * nt + j];
      res.MOTP_sum += frame_sum;
    }
  }

  // MT / PT / ML / Frag
  double mt = 0, at_least_02 = 0;
  for (int g = 0; g < num_gt_ids; ++g) {
    if (gt_id_count[g] <= 0) continue;
    const double ratio = gt_matched_count[g] / gt_id_count[g];
    if (ratio > 0.8) mt += 1;
    if (ratio >= 0.2) at_least_02 += 1;
  }
  res.MT = mt;
  res.PT = at_least_02 - mt;
  res.ML = num_gt_ids - res.MT - res.PT;
  for (double c : gt_frag_count)
    if (c > 0) res.Frag += c - 1;
  res.CLR_Frames = data.num_timesteps;
  ComputeClearFinalFields(res);
  return res;
}

void ComputeClearFinalFields(ClearResult& r) {
  const double num_gt_ids = r.MT + r.ML + r.PT;
  r.MTR = r.MT / std::max(1.0, num_gt_ids);
  r.MLR = r.ML / std::max(1.0, num_gt_ids);
  r.PTR = r.PT / std::max(1.0, num_gt_ids);
  r.CLR_Re = r.CLR_TP / std::max(1.0, r.CLR_TP + r.CLR_FN);
  r.CLR_Pr = r.CLR_TP / std::max(1.0, r.CLR_TP + r.CLR_FP);
  r.MODA = (r.CLR_TP - r.CLR_FP) / std::max(1.0, r.CLR_TP + r.CLR_FN);
  r.MOTA = (r.CLR_TP - r.CLR_FP - r.IDSW) / std::max(1.0, r.CLR_TP + r.CLR_FN);
  r.MOTP = r.MOTP_sum / std::max(1.0, r.CLR_TP);
  r.sMOTA = (r.MOTP_sum - r.CLR_FP - r.IDSW) / std::max(1.0, r.CLR_TP + r.CLR_FN);
  r.CLR_F1 = r.CLR_TP / std::max(1.0, r.CLR_TP + 0.5 * r.CLR_FN + 0.5 * r.CLR_FP);
  r.FP_per_frame = r.CLR_FP / std::max(1.0, r.CLR_Frames);
  const double safe_log_idsw = r.IDSW > 0 ? std::log10(r.IDSW) : r.IDSW;
  r.MOTAL = (r.CLR_TP - r.CLR_FP - safe_log_idsw) / std::max(1.0, r.CLR_TP + r.CLR_FN);
}

double MotpStar(const ClearResult& res) {
  return res.MOTP_sum / std::max(1.0, res.CLR_TP + res.CLR_FN);
}

}  // namespace ldt::metrics
