#pragma once
// `ldtrack tune`: every grid point (scenarios/tune/grid.h) of one tracker on one or more
// scenarios, scored together (all their sequences combined) by the project's evaluator.
// With the cache (default) each scenario is rendered and detected once (tune_cache.h) and only the
// tracker re-runs per grid point (for LDTrack its encoder's outputs are cached too: the frame's,
// and with tracking.zoom_crop the crop's, unless the grid varies zoom_crop); without it every
// point renders and detects again (the reference for the cache's saving). Grid points are the shard
// items (--shard K/N, key = point index), so shards of one grid can run on different machines and
// `ldtrack merge` joins them.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scenarios/run/run_config.h"
#include "scenarios/scenario/scenario_spec.h"
#include "scenarios/shard/shard.h"
#include "scenarios/tune/grid.h"

namespace ldt::scenarios {

struct TuneOptions {
  std::vector<ScenarioSpec> scenarios;  // validated; at least one unless `data` is given
  std::filesystem::path data;           // or a dataset folder (`ldtrack generate` or MOTChallenge)
  int max_frames = 0;                   // data: first frames only (0 = all)
  std::vector<std::string> cameras;     // data: sequences of these cameras only (empty = all)
  double min_score = 0.0;               // detections scoring below this are dropped
  std::string benchmark = "MOT17";      // evaluation preprocessing: MOT17 or MOT15
  std::string tracker = "bytetrack";    // TunableTrackers()
  std::string detector = "sim";         // detections of the baselines
  std::vector<GridAxis> axes;
  std::string metric = "MOTA";  // TuneMetricNames(); higher is better
  ShardSpec shard;
  bool cache = true;
  std::filesystem::path out;  // OUT/cache/ (ground truth), OUT/.work/ (scratch)
  bool progress = true;
  std::filesystem::path
      ldtrack_weights;  // LDTrack tracker and detector weights; empty: the committed ones
};

/// One evaluated grid point.
struct TuneRow {
  size_t point = 0;                       // index in the whole grid
  std::vector<std::string> values;        // per axis
  std::map<std::string, double> metrics;  // TuneColumns(), rounded as tune.csv writes them
};

struct TuneResult {
  std::string tracker, detector, metric;
  std::vector<GridAxis> axes;
  std::vector<std::string> scenarios;  // names with seeds "name@seed", in order
  std::string shard = "1/1";
  size_t grid_size = 0;
  std::vector<TuneRow> rows;  // by point
  // timings of this process (not part of the merged result)
  double capture_seconds = 0;   // rendering + detection
  double tracking_seconds = 0;  // tracker + evaluation over all points
  double encode_seconds = 0;    // LDTrack: SFEN on every cached frame and crop (once)
};

/// Metrics --metric accepts.
std::vector<std::string> TuneMetricNames();
/// Metric columns of tune.csv, in order.
std::vector<std::string> TuneColumns();

/// Checks the options (names the flag); throws ldt::InputError.
void CheckTuneOptions(const TuneOptions& options);

/// Evaluates this shard's grid points.
TuneResult RunTune(const TuneOptions& options);

/// Rounds a metric as tune.csv stores it (counts to integers, ratios to 6 decimals).
double RoundMetric(const std::string& column, double value);

/// The row with the highest `metric` (ties: the lowest point index). LDT_CHECK on no rows.
const TuneRow& BestRow(const TuneResult& result);

}  // namespace ldt::scenarios
