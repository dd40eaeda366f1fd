#include "metrics/sequence_metrics.h"

namespace ldt::metrics {

SequenceMetrics EvaluateSequence(const SequenceData& data, ClearDetail* detail) {
  SequenceMetrics m;
  m.name = data.name;
  m.seq_length = data.num_timesteps;
  m.clear = EvaluateClear(data, detail);
  m.identity = EvaluateIdentity(data);
  m.hota = EvaluateHota(data);
  m.count.Dets = data.num_tracker_dets;
  m.count.GT_Dets = data.num_gt_dets;
  m.count.IDs = data.num_tracker_ids;
  m.count.GT_IDs = data.num_gt_ids;
  return m;
}

}  // namespace ldt::metrics
