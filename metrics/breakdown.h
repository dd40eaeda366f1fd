#pragma once
// Breakdowns no MOTChallenge reference gives: recall-like CLEAR figures per bin of a per-GT-row
// attribute (visibility, occluder type, lighting level, pose), on the full-sequence matching (the
// bins never change which boxes match).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "metrics/clear_mot.h"
#include "metrics/preprocessing.h"
#include "motchallenge/mot_file.h"

namespace ldt::metrics {

/// Attributes of one ground-truth row (frame, id) from the test bed's extra ground truth.
/// Absent values are empty / negative.
struct GtAttributes {
  double visibility = -1.0;  // visible fraction in [0, 1]
  std::string occluder;      // none | person | scene | border
  double lighting = -1.0;    // light level in [0, 1]
  std::string pose;          // walk | stand | sit | bend
};

/// (frame, id) -> attributes.
using AttributeTable = std::map<std::pair<int, long long>, GtAttributes>;

/// Parses the extra ground truth CSV: a header naming the columns (frame and id required; any of
/// visibility, occluder, lighting, pose; other columns ignored), then one row per gt row. Throws
/// ldt::InputError with "<name>:<line>: ..." for a malformed row or an unknown occluder/pose value.
AttributeTable ParseAttributeCsv(const std::string& text, const std::string& name);

/// Reads a file with ParseAttributeCsv.
AttributeTable ReadAttributeCsv(const std::filesystem::path& path);

/// Figures of one bin. recall = TP / gt_rows, MOTP = iou_sum / TP, MOTP* = iou_sum / gt_rows.
struct BinStats {
  std::string group;  // "visibility", "occluder", "lighting", "pose"
  std::string bin;    // "[0.1,0.4)", "person", "dark", "walk", ...
  double gt_rows = 0, TP = 0, FN = 0, IDSW = 0, iou_sum = 0;
  double Recall() const { return TP / std::max(1.0, gt_rows); }
  double Motp() const { return iou_sum / std::max(1.0, TP); }
  double MotpStar() const { return iou_sum / std::max(1.0, gt_rows); }
};

/// Bins of one sequence, in a fixed order (visibility, occluder, lighting, pose; empty bins kept).
/// Visibility comes from `attributes` when given, else from the gt file's visibility column
/// (rows with visibility < 0 fall in no visibility bin); the other groups need `attributes`.
std::vector<BinStats> ComputeBreakdown(const SequenceData& data, const ClearDetail& detail,
                                       const mot::MotFile& gt, const AttributeTable* attributes);

/// Sums bins of several sequences (same group/bin layout) into one list.
std::vector<BinStats> CombineBreakdowns(const std::vector<std::vector<BinStats>>& per_sequence);

}  // namespace ldt::metrics
