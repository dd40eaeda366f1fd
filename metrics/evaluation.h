#pragma once
// Whole evaluation of one tracker: read files, preprocess, score every sequence, combine, and
// (optionally) the breakdowns and timelines.
#include <string>
#include <vector>

#include "metrics/breakdown.h"
#include "metrics/combine.h"
#include "metrics/dataset_layout.h"
#include "metrics/timeline_plot.h"

namespace ldt::metrics {

/// Options of an evaluation run.
struct EvalOptions {
  Benchmark benchmark = Benchmark::kMOT17;
  bool breakdown = false;  // compute bins and timelines
};

/// Results of one sequence.
struct SequenceEvaluation {
  SequenceMetrics metrics;
  std::vector<BinStats> bins;   // with breakdown only
  Timeline timeline;            // with breakdown only
  bool has_attributes = false;  // extra.csv was read
};

/// Results of all sequences and their combination.
struct EvaluationReport {
  Benchmark benchmark = Benchmark::kMOT17;
  std::string tracker;
  bool breakdown = false;
  std::vector<SequenceEvaluation> sequences;
  SequenceMetrics combined;
  std::vector<BinStats> combined_bins;
};

/// Sequence length: seqinfo.ini's seqLength when present, else the largest frame in gt or results.
int SequenceLength(const SequenceInput& input, const mot::MotFile& gt, const mot::MotFile& result);

/// Evaluates the sequences (see SequenceInput); throws ldt::InputError for bad files.
EvaluationReport Evaluate(const std::vector<SequenceInput>& inputs, const EvalOptions& options,
                          const std::string& tracker_name = "");

}  // namespace ldt::metrics
