#pragma once
// TrackEval's combine_sequences for each metric: sums of the count fields with recomputed ratios
// (CLEAR, Identity, Count); for HOTA summed TP/FN/FP, AssA/AssRe/AssPr and LocA weighted by
// HOTA_TP.
#include <string>
#include <vector>

#include "metrics/sequence_metrics.h"

namespace ldt::metrics {

/// The name TrackEval gives the combination over sequences.
inline const std::string kCombinedName = "COMBINED_SEQ";

/// Combines per-sequence metrics into one "COMBINED_SEQ" entry (seq_length is the total).
SequenceMetrics CombineSequences(const std::vector<SequenceMetrics>& sequences);

}  // namespace ldt::metrics
