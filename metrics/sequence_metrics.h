#pragma once
// All metrics of one sequence (CLEAR, Identity, HOTA, Count), computed from preprocessed data.
#include <string>

#include "metrics/clear_mot.h"
#include "metrics/hota.h"
#include "metrics/identity.h"
#include "metrics/preprocessing.h"

namespace ldt::metrics {

/// TrackEval's Count fields.
struct CountResult {
  double Dets = 0, GT_Dets = 0, IDs = 0, GT_IDs = 0;
};

/// Every metric of one sequence (or of the combination "COMBINED_SEQ").
struct SequenceMetrics {
  std::string name;
  int seq_length = 0;  // frames (summed for the combination)
  ClearResult clear;
  IdentityResult identity;
  HotaResult hota;
  CountResult count;
};

/// Evaluates every metric on one preprocessed sequence; fills `detail` with the CLEAR matching.
SequenceMetrics EvaluateSequence(const SequenceData& data, ClearDetail* detail = nullptr);

}  // namespace ldt::metrics
