#pragma once
// The parameter grid of `ldtrack tune`: `--grid NAME=V1,V2,...` (a list) or
// `--grid NAME=START:STOP:STEP` (an inclusive range). NAME is a key of the tuned tracker's section
// of the run config (scenarios/run/run_config.h: n_reid, sigma_cls, sigma_iou for ldtrack;
// max_age, min_hits, iou_threshold for sort; track_thresh, match_thresh, track_buffer for
// bytetrack; max_age, n_init, max_cosine_distance for deepsort; ...). Grid points are the
// cartesian product in --grid order, the last axis varying fastest; point i is the i-th of them.
#include <string>
#include <vector>

#include "scenarios/run/run_config.h"

namespace ldt::scenarios {

/// One --grid argument, expanded.
struct GridAxis {
  std::string argument;             // the --grid text as given (for messages)
  std::string name;                 // parameter key, e.g. "n_reid"
  std::vector<std::string> values;  // value texts in order (YAML scalars)
};

/// Tracker names `ldtrack tune --tracker` accepts.
std::vector<std::string> TunableTrackers();

/// Parses one --grid argument. Throws ldt::InputError "--grid <arg>: <reason>" (no '=', empty
/// name, empty or non-numeric value, a range with step <= 0 or stop < start, too many values).
GridAxis ParseGridArg(const std::string& argument);

/// Checks every axis against `tracker`'s config section: known key, every value accepted by the
/// run config reader and Validate(); a parameter given twice. Throws "--grid <arg>: <reason>".
void CheckGrid(const std::string& tracker, const std::vector<GridAxis>& axes,
               const RunConfig& base);

/// Number of grid points (product of the axis sizes).
size_t GridSize(const std::vector<GridAxis>& axes);

/// The value texts of grid point `index` (one per axis).
std::vector<std::string> GridPointValues(const std::vector<GridAxis>& axes, size_t index);

/// The run config YAML of one grid point: `<tracker>:` with the point's keys (what
/// `ldtrack run --config` reads, and what best.yaml holds).
std::string GridPointYaml(const std::string& tracker, const std::vector<GridAxis>& axes,
                          const std::vector<std::string>& values);

/// `base` with grid point `values` applied (through the run config reader, so checks and
/// messages are the same as `ldtrack run --config`).
RunConfig ApplyGridPoint(const RunConfig& base, const std::string& tracker,
                         const std::vector<GridAxis>& axes, const std::vector<std::string>& values);

}  // namespace ldt::scenarios
