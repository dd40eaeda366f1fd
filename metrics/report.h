#pragma once
// Output of an evaluation: JSON with TrackEval's field names (ratios as fractions), CSV, and the
// printed table (percentages like TrackEval's console output).
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "metrics/evaluation.h"

namespace ldt::metrics {

/// Every scalar field of one sequence in TrackEval's order and names (CLEAR, then MOTP_dist and
/// the paper's "MOTP*", Identity, HOTA means over alpha, "HOTA_alpha0.5", Count).
std::vector<std::pair<std::string, double>> ScalarFields(const SequenceMetrics& m);

/// One sequence as a flat JSON object: seq_length, benchmark, preproc, threshold, then ScalarFields
/// (counts as integers), and "HOTA_per_alpha" with the 19-alpha arrays.
nlohmann::json SequenceToJson(const SequenceMetrics& m, Benchmark benchmark);

/// The whole report: {"benchmark", "tracker", "sequences": {<seq>: ..., "COMBINED_SEQ": ...},
/// "breakdown": {<seq>|"COMBINED_SEQ": [bins]} (with breakdown only)}.
nlohmann::json ReportToJson(const EvaluationReport& report);

/// CSV: header "seq,<fields>" and one row per sequence, then COMBINED_SEQ; values at full
/// precision.
std::string ReportToCsv(const EvaluationReport& report);

/// CSV of the breakdown bins: seq,group,bin,gt_rows,TP,FN,IDSW,recall,MOTP,MOTP*.
std::string BreakdownToCsv(const EvaluationReport& report);

/// The console table (values x100 for ratios, as TrackEval prints), plus the breakdown if any.
std::string FormatReportTable(const EvaluationReport& report);

}  // namespace ldt::metrics
