#include "metrics/evaluation.h"

#include <algorithm>

#include "motchallenge/seqinfo.h"

namespace ldt::metrics {

int SequenceLength(const SequenceInput& input, const mot::MotFile& gt, const mot::MotFile& result) {
  if (input.seqinfo) return mot::ReadSeqInfo(*input.seqinfo).seq_length;
  return std::max(gt.max_frame, result.max_frame);
}

EvaluationReport Evaluate(const std::vector<SequenceInput>& inputs, const EvalOptions& options,
                          const std::string& tracker_name) {
  EvaluationReport report;
  report.benchmark = options.benchmark;
  report.tracker = tracker_name;
  report.breakdown = options.breakdown;
  std::vector<SequenceMetrics> all;
  std::vector<std::vector<BinStats>> all_bins;
  for (const auto& input : inputs) {
    const mot::MotFile gt = mot::ReadMotFile(input.gt_file, mot::MotFileKind::kGroundTruth);
    const mot::MotFile res = mot::ReadMotFile(input.result_file, mot::MotFileKind::kResult);
    const int length = SequenceLength(input, gt, res);
    const SequenceData data = PreprocessSequence(gt, res, length, options.benchmark, input.name);
    SequenceEvaluation ev;
    ClearDetail detail;
    ev.metrics = EvaluateSequence(data, options.breakdown ? &detail : nullptr);
    if (options.breakdown) {
      AttributeTable attributes;
      if (input.extra_csv) {
        attributes = ReadAttributeCsv(*input.extra_csv);
        ev.has_attributes = true;
      }
      ev.bins = ComputeBreakdown(data, detail, gt, ev.has_attributes ? &attributes : nullptr);
      ev.timeline = BuildTimeline(data, detail);
      all_bins.push_back(ev.bins);
    }
    all.push_back(ev.metrics);
    report.sequences.push_back(std::move(ev));
  }
  report.combined = CombineSequences(all);
  if (options.breakdown) report.combined_bins = CombineBreakdowns(all_bins);
  return report;
}

}  // namespace ldt::metrics
