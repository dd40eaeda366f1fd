#pragma once
// Builds a tracker by name from one bundle of per-tracker configurations.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracker/bytetrack/bytetrack_config.h"
#include "tracker/core/tracker.h"
#include "tracker/deepsort/deepsort_config.h"
#include "tracker/ldtrack/config.h"
#include "tracker/sort/sort_config.h"

namespace ldt::tracker {

/// The configuration of every tracker kind; MakeTracker reads the one it builds.
struct TrackerConfigs {
  SortConfig sort;
  DeepSortConfig deepsort;
  ByteTrackConfig bytetrack;
  /// LDTrack's track-management thresholds; unset: those stored with the weights.
  ldtrack::TrackManagementOverrides ldtrack;  ///< thresholds replacing the weights' JSON values
  std::string ldtrack_weights;  ///< LDTrack weights file; empty: the committed small weights
  uint64_t ldtrack_seed = 0;    ///< seed of LDTrack's noise boxes Z_T^S
};

/// Names MakeTracker accepts, in the order error messages list them.
std::vector<std::string> TrackerNames();

/// Whether tracker `name` reads the frame's image (deepsort's appearance, ldtrack's network).
bool TrackerNeedsImages(const std::string& name);

/// Builds the tracker called `name` ("sort", "deepsort", "bytetrack") after validating its config.
/// Throws ldt::InputError listing the valid names for an unknown name.
std::unique_ptr<Tracker> MakeTracker(const std::string& name, const TrackerConfigs& configs);

}  // namespace ldt::tracker
