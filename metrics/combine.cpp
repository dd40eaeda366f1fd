#include "metrics/combine.h"

#include <algorithm>

namespace ldt::metrics {

SequenceMetrics CombineSequences(const std::vector<SequenceMetrics>& seqs) {
  SequenceMetrics c;
  c.name = kCombinedName;
  for (const auto& s : seqs) {
    c.seq_length += s.seq_length;
    // CLEAR: summed fields
    c.clear.CLR_TP += s.clear.CLR_TP;
    c.clear.CLR_FN += s.clear.CLR_FN;
    c.clear.CLR_FP += s.clear.CLR_FP;
    c.clear.IDSW += s.clear.IDSW;
    c.clear.MT += s.clear.MT;
    c.clear.PT += s.clear.PT;
    c.clear.ML += s.clear.ML;
    c.clear.Frag += s.clear.Frag;
    c.clear.CLR_Frames += s.clear.CLR_Frames;
    c.clear.MOTP_sum += s.clear.MOTP_sum;
    // Identity
    c.identity.IDTP += s.identity.IDTP;
    c.identity.IDFN += s.identity.IDFN;
    c.identity.IDFP += s.identity.IDFP;
    // Count
    c.count.Dets += s.count.Dets;
    c.count.GT_Dets += s.count.GT_Dets;
    c.count.IDs += s.count.IDs;
    c.count.GT_IDs += s.count.GT_IDs;
  }
  ComputeClearFinalFields(c.clear);
  ComputeIdentityFinalFields(c.identity);

  // HOTA: sums, then HOTA_TP-weighted association and localisation
  HotaResult& h = c.hota;
  AlphaArray loca_weighted{};
  for (int a = 0; a < kNumAlphas; ++a) {
    for (const auto& s : seqs) {
      h.HOTA_TP[a] += s.hota.HOTA_TP[a];
      h.HOTA_FN[a] += s.hota.HOTA_FN[a];
      h.HOTA_FP[a] += s.hota.HOTA_FP[a];
    }
    double ass_a = 0, ass_re = 0, ass_pr = 0;
    for (const auto& s : seqs) {
      ass_re += s.hota.AssRe[a] * s.hota.HOTA_TP[a];
      ass_pr += s.hota.AssPr[a] * s.hota.HOTA_TP[a];
      ass_a += s.hota.AssA[a] * s.hota.HOTA_TP[a];
      loca_weighted[a] += s.hota.LocA[a] * s.hota.HOTA_TP[a];
    }
    h.AssRe[a] = ass_re / std::max(1.0, h.HOTA_TP[a]);
    h.AssPr[a] = ass_pr / std::max(1.0, h.HOTA_TP[a]);
    h.AssA[a] = ass_a / std::max(1.0, h.HOTA_TP[a]);
    h.LocA[a] = std::max(1e-10, loca_weighted[a]) / std::max(1e-10, h.HOTA_TP[a]);
  }
  ComputeHotaFinalFields(h);
  return c;
}

}  // namespace ldt::metrics
