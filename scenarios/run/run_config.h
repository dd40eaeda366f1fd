#pragma once
// The tunable parameters of `ldtrack run` in one YAML file (--config FILE.yaml), written by hand or
// by the tuning tool. Sections and keys are checked: an unknown key is an error naming its path.
//
//   sort:         max_age, min_hits, iou_threshold, min_detection_score
//   deepsort:     max_cosine_distance, gallery_budget, max_iou_distance, max_age, n_init,
//                 gate_only_position, min_detection_score, max_output_time_since_update,
//                 reid_weights ("default" = the committed CNN weights, "" = colour histogram),
//                 min_detection_height, nms_max_overlap (deep_sort_app's preprocessing)
//   bytetrack:    track_thresh, low_thresh, match_thresh, second_match_thresh,
//                 unconfirmed_match_thresh, new_track_margin, track_buffer, frame_rate, fuse_score,
//                 duplicate_iou_distance, min_box_area, max_aspect_ratio, pixel_inclusive_iou
//   ldtrack:      sigma_cls, sigma_iou, n_reid, detect_nms_iou, sigma_birth, birth_frames
//                 (LDTrack's thresholds and birth rule, tracker/ldtrack/config.h; each one
//                 given replaces the weights' JSON value, the others keep it), weights (LDTrack
//                 tracker and detector weights file)
//   sim_detector: every SimDetectorConfig field except seed (the scenario seed is used)
//   hog:          every HogDetectorConfig field
#include <filesystem>
#include <string>
#include <vector>

#include "tracker/factory/tracker_factory.h"
#include "tracker/detection/hog_detector.h"
#include "tracker/detection/sim_detector.h"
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

/// Section names accepted at the top level of a run config file, in message order.
std::vector<std::string> RunConfigSections();

/// Reads a run config file over the defaults. Throws ldt::InputError "<file>:<line>: <key path>:
/// <reason>" for an unknown section or key or a bad value, and names the file if it is unreadable.
RunConfig LoadRunConfig(const std::filesystem::path& path);

/// Parses run config YAML text (`file` names it in messages).
RunConfig ParseRunConfig(const std::string& text, const std::string& file);

}  // namespace ldt::scenarios
