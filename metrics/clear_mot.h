#pragma once
// CLEAR MOT metrics, a port of TrackEval's metrics/clear.py (threshold IoU 0.5), plus the paper's
// MOTP* (eq. 16: sum of matched IoU over the number of ground-truth boxes).
#include <vector>

#include "metrics/preprocessing.h"

namespace ldt::metrics {

/// TrackEval's CLEAR fields. Counts are stored as double like TrackEval's numpy values; ratios are
/// fractions in [0, 1] (MOTA/MODA/sMOTA can be negative).
struct ClearResult {
  // summed fields
  double CLR_TP = 0, CLR_FN = 0, CLR_FP = 0, IDSW = 0, MT = 0, PT = 0, ML = 0, Frag = 0;
  double CLR_Frames = 0;
  double MOTP_sum = 0;
  // derived
  double MOTA = 0, MOTP = 0, MODA = 0, CLR_Re = 0, CLR_Pr = 0, MTR = 0, PTR = 0, MLR = 0, sMOTA = 0;
  double CLR_F1 = 0, FP_per_frame = 0, MOTAL = 0;
};

/// Per ground-truth detection outcome of the CLEAR matching (for breakdowns and timelines):
/// [timestep][gt det] in SequenceData order.
struct ClearDetail {
  std::vector<std::vector<int>> matched_tracker;  // tracker index, -1 when missed
  std::vector<std::vector<double>> matched_iou;   // IoU of the match, 0 when missed
  std::vector<std::vector<char>> is_switch;       // 1 when the match is an ID switch
};

/// CLEAR MOT of one preprocessed sequence; fills `detail` when given.
ClearResult EvaluateClear(const SequenceData& data, ClearDetail* detail = nullptr);

/// Recomputes the derived fields from the summed ones (TrackEval's _compute_final_fields).
void ComputeClearFinalFields(ClearResult& res);

/// The paper's MOTP*: MOTP_sum / max(1, CLR_TP + CLR_FN).
double MotpStar(const ClearResult& res);

}  // namespace ldt::metrics
