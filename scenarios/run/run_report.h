#pragma once
// report.md of `ldtrack run`: a combined table (one row per tracker) and per-sequence tables, as a
// person reads them (ratios in percent like TrackEval's console output, counts as integers).
#include <string>
#include <vector>

#include "metrics/evaluation.h"

namespace ldt::scenarios {

/// One tracker's evaluation and its speed (camera-frames/s of Update alone).
struct TrackerResult {
  std::string name;
  metrics::EvaluationReport report;
  double frames_per_second = 0;
};

/// The combined table (Markdown): Tracker, HOTA, MOTA, MOTP, MOTP*, IDF1, DetA, AssA, IDSW, Frag,
/// MT, ML, FP, FN, GT dets, frames/s.
std::string CombinedTable(const std::vector<TrackerResult>& results);

/// The whole report.md: `header_lines` (already Markdown), the combined table, per-sequence tables.
std::string ReportMarkdown(const std::string& title, const std::vector<std::string>& header_lines,
                           const std::vector<TrackerResult>& results);

}  // namespace ldt::scenarios
