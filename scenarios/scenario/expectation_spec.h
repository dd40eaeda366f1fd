#pragma once
// What a suite scenario expects of each tracker (`expectations:`), and the reduced run of each
// test tier (`tiers:`), as read from the scenario file. Format:
//
//   expectations:                    # the full tier (the scenario as written)
//     bytetrack: {MOTA: ">= 0.55", IDF1: ">= 0.5", IDSW: "<= 12"}
//     sort: {detector: sim, MOTA: ">= 0.40"}
//   tiers:
//     short:                          # a CI-sized run: overrides, then its own expectations
//       frames: 60
//       cameras: [front]
//       width: 320
//       height: 240
//       expectations:
//         bytetrack: {MOTA: ">= 0.50"}
//
// A threshold is "<op> <number>" with op one of >=, <=, >, <, ==. Ratios (MOTA, IDF1, HOTA, ...)
// are fractions as in TrackEval's values (0.55, not 55 %); counts (IDSW, FP, ...) are integers.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ldt::scenarios {

/// One comparison: `metric op threshold`.
struct MetricExpectation {
  std::string metric;  // one of ExpectationMetricNames()
  std::string op;      // ">=", "<=", ">", "<", "=="
  double threshold = 0;
  /// True when `value` satisfies the comparison.
  bool Holds(double value) const;
};

/// What one tracker must reach on one scenario (and tier).
struct TrackerExpectation {
  std::string tracker;                    // sort, deepsort, bytetrack, ldtrack
  std::string detector = "sim";           // the detection source of the run
  std::vector<MetricExpectation> checks;  // in file order
};

/// A reduced run of the scenario for one tier (unset fields keep the scenario's values).
struct TierSpec {
  std::optional<int> frames;
  std::vector<std::string> cameras;  // empty: the scenario's
  std::optional<int> width, height;  // px, every rendered camera
  std::vector<TrackerExpectation> expectations;
};

/// Metric names an expectation may use (the combined TrackEval fields of report.json).
std::vector<std::string> ExpectationMetricNames();

}  // namespace ldt::scenarios
