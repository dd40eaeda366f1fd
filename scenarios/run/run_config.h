#pragma once
// The tunable parameters of `ldtrack run` in one YAML file (--config FILE.yaml), written by hand or
// by the tuning tool. Sections: sort, deepsort, bytetrack, ldtrack (LDTrack's thresholds and birth
// rule, each one given replacing the weights' JSON value, and its weights file), sim_detector
// (every SimDetectorConfig field except seed: the scenario seed is used) and hog. The keys, their
// ranges and meaning come from each config struct's VisitFields; `ldtrack run --print-config`
// prints them all. Sections and keys are checked: an unknown key is an error naming its path.
#include <filesystem>
#include <string>
#include <vector>

#include "tracker/detection/hog_detector.h"
#include "tracker/detection/sim_detector.h"
#include "tracker/factory/tracker_factory.h"
#include "tracker/ldtrack/config.h"

namespace ldt::scenarios {

struct RunConfig {
  tracker::TrackerConfigs trackers;
  tracker::SimDetectorConfig sim_detector;
  tracker::HogDetectorConfig hog;
  // the ldtrack section's thresholds: each key given replaces the weights' JSON value
  tracker::ldtrack::TrackManagementOverrides ldtrack;
  /// Validates every section; throws ldt::InputError naming the field.
  void Validate() const;
};

/// Every section and key with its default, range and meaning, as a commented YAML file a user can
/// edit (`ldtrack run --print-config`); generated from the config structs' VisitFields.
std::string RunConfigReference();

/// Section names accepted at the top level of a run config file, in message order.
std::vector<std::string> RunConfigSections();

/// Reads a run config file over the defaults. Throws ldt::InputError "<file>:<line>: <key path>:
/// <reason>" for an unknown section or key or a bad value, and names the file if it is unreadable.
RunConfig LoadRunConfig(const std::filesystem::path& path);

/// Parses run config YAML text (`file` names it in messages).
RunConfig ParseRunConfig(const std::string& text, const std::string& file);

}  // namespace ldt::scenarios
