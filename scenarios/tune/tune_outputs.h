#pragma once
// What `ldtrack tune` (and `ldtrack merge` of tune shards) writes to OUT:
//   tune.json      the run: tracker, detector, metric, grid axes, scenarios, shard, grid size
//   tune.csv       point,<axis...>,HOTA,MOTA,IDF1,MOTP,IDSW,FP,FN  one row per evaluated point
//   tune.md        the same as a Markdown table, best point first in a header line
//   best.yaml      the best point as a run config (`ldtrack run --config OUT/best.yaml`)
//   heatmap.png    metric over the first two axes (best over the other axes), when >= 2 axes
//   line_<axis>.png  metric against each axis (best over the other axes)
// A shard's OUT holds only its rows; best.yaml and the plots are written for a complete grid.
#include <filesystem>
#include <string>

#include "scenarios/tune/tune_run.h"

namespace ldt::scenarios {

/// tune.csv text.
std::string TuneCsv(const TuneResult& result);
/// tune.md text.
std::string TuneMarkdown(const TuneResult& result);
/// best.yaml text (comment header + the tracker section).
std::string BestYaml(const TuneResult& result);
/// Writes every output above (plots and best.yaml only when all grid points are present).
void WriteTuneOutputs(const TuneResult& result, const std::filesystem::path& out);
/// Reads OUT/tune.json and OUT/tune.csv back; throws ldt::InputError naming the file.
TuneResult ReadTuneOutputs(const std::filesystem::path& dir);
/// Best value of `metric` for each value of axis `axis` (over all other axes), in axis order.
std::vector<double> BestAlongAxis(const TuneResult& result, size_t axis);

}  // namespace ldt::scenarios
