#pragma once
// HOTA (Luiten et al. 2020), a port of TrackEval's metrics/hota.py: 19 localisation thresholds
// alpha = 0.05, 0.10, ..., 0.95; per alpha DetA, AssA, LocA and their recall/precision parts.
#include <array>

#include "metrics/preprocessing.h"

namespace ldt::metrics {

constexpr int kNumAlphas = 19;
using AlphaArray = std::array<double, kNumAlphas>;

/// The alpha thresholds as numpy.arange(0.05, 0.99, 0.05) computes them.
const AlphaArray& HotaAlphas();

/// TrackEval's HOTA fields: arrays over the alphas, plus HOTA(0), LocA(0), HOTALocA(0).
struct HotaResult {
  AlphaArray HOTA_TP{}, HOTA_FN{}, HOTA_FP{};
  AlphaArray HOTA{}, DetA{}, AssA{}, DetRe{}, DetPr{}, AssRe{}, AssPr{}, LocA{}, OWTA{};
  double HOTA0 = 0, LocA0 = 0, HOTALocA0 = 0;  // "HOTA(0)", "LocA(0)", "HOTALocA(0)"
};

/// HOTA of one preprocessed sequence.
HotaResult EvaluateHota(const SequenceData& data);

/// Recomputes DetRe, DetPr, DetA, HOTA, OWTA and the (0) fields from TP/FN/FP, AssA and LocA.
void ComputeHotaFinalFields(HotaResult& res);

/// Mean over the alphas (how TrackEval summarises an array field).
double AlphaMean(const AlphaArray& values);

}  // namespace ldt::metrics
