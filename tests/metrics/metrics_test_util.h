#pragma once
// Helpers for the metrics tests: evaluate MOTChallenge text held in strings.
#include <string>

#include "metrics/preprocessing.h"
#include "metrics/sequence_metrics.h"
#include "motchallenge/mot_file.h"

namespace ldt::metrics::testing {

/// Parses gt and result text, preprocesses with `benchmark` and evaluates every metric.
/// `num_timesteps` 0 means the largest frame in either text.
inline SequenceMetrics EvaluateText(const std::string& gt_text, const std::string& res_text,
                                    Benchmark benchmark = Benchmark::kMOT15, int num_timesteps = 0,
                                    ClearDetail* detail = nullptr,
                                    SequenceData* data_out = nullptr) {
  const mot::MotFile gt = mot::ParseMotText(gt_text, "gt.txt", mot::MotFileKind::kGroundTruth);
  const mot::MotFile res = mot::ParseMotText(res_text, "res.txt", mot::MotFileKind::kResult);
  const int n = num_timesteps > 0 ? num_timesteps : std::max(gt.max_frame, res.max_frame);
  const SequenceData data = PreprocessSequence(gt, res, n, benchmark, "seq");
  if (data_out) *data_out = data;
  return EvaluateSequence(data, detail);
}

/// A gt row "frame,id,left,top,width,height,1,1,1" (conf 1, class 1 pedestrian, visibility 1).
inline std::string GtRow(int frame, int id, double left, double top, double w = 50, double h = 100,
                         int conf = 1, int cls = 1, double visibility = 1.0) {
  return std::to_string(frame) + "," + std::to_string(id) + "," + std::to_string(left) + "," +
         std::to_string(top) + "," + std::to_string(w) + "," + std::to_string(h) + "," +
         std::to_string(conf) + "," + std::to_string(cls) + "," + std::to_string(visibility) + "\n";
}

/// A result row "frame,id,left,top,width,height,1,-1,-1,-1".
inline std::string ResRow(int frame, int id, double left, double top, double w = 50,
                          double h = 100) {
  return std::to_string(frame) + "," + std::to_string(id) + "," + std::to_string(left) + "," +
         std::to_string(top) + "," + std::to_string(w) + "," + std::to_string(h) + ",1,-1,-1,-1\n";
}

}  // namespace ldt::metrics::testing
