#pragma once
// Identity metrics (IDF1, IDR, IDP), a port of TrackEval's metrics/identity.py: one global
// assignment of gt ids to tracker ids minimising IDFN + IDFP (a det pair counts with IoU >= 0.5),
// solved exactly on the sparse graph of co-occurring id pairs (sparse_matching.h) instead of
// TrackEval's dense (G + T)^2 matrices: memory O(rows + pairs).
#include "metrics/preprocessing.h"

namespace ldt::metrics {

/// TrackEval's Identity fields; counts as double, ratios as fractions.
struct IdentityResult {
  double IDTP = 0, IDFN = 0, IDFP = 0;
  double IDF1 = 0, IDR = 0, IDP = 0;
};

/// Identity metrics of one preprocessed sequence.
IdentityResult EvaluateIdentity(const SequenceData& data);

/// Recomputes IDF1, IDR, IDP from the counts.
void ComputeIdentityFinalFields(IdentityResult& res);

}  // namespace ldt::metrics
