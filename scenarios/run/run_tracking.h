#pragma once
// `ldtrack run`: frames from a scenario (online) or a dataset, one detector, several trackers on
// identical frames and detections, scored by the project's evaluator. OUT gets TrackEval's layout:
//   OUT/gt/<seq>/gt/gt.txt, gt/extra.csv, seqinfo.ini (a dataset sequence without gt/gt.txt is
//                                              tracked and written, and not scored)
//   OUT/trackers/<tracker>/data/<seq>.txt     MOTChallenge rows frame,id,l,t,w,h,score,-1,-1,-1
//   OUT/report.json, OUT/report.md            metrics per sequence and COMBINED_SEQ, per tracker
//   OUT/videos/<seq>.mp4                       overlay of one tracker (.avi when MP4 is
//   unavailable) OUT/detections/<seq>.txt                   with save_detections: the detector's
//   boxes, rows
//                                              frame,k,l,t,w,h,score,-1,-1,-1 (k = index in the
//                                              frame, so `ldtrack eval` scores detection alone:
//                                              DetRe, DetPr, DetA; the rows read as det/det.txt
//                                              too)
//   OUT/run.json                               the run's settings and timings
// Everything is written into OUT/.partial-<pid>/ and moved into place at the end, so a failed
// run leaves no half-written output.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/run/run_config.h"
#include "scenarios/scenario/scenario_spec.h"

namespace ldt::scenarios {

struct RunOptions {
  std::optional<ScenarioSpec> scenario;  // online source (validated spec)
  std::filesystem::path data;            // or a dataset folder (when no scenario)
  int max_frames = 0;                    // dataset: first frames only (0 = all)
  std::vector<std::string> cameras;      // dataset: cameras to use (empty = all)
  std::optional<uint64_t> seed;          // dataset: detector seed override
  std::vector<std::string> trackers;     // names for tracker::MakeTracker, in table order
  std::string detector = "sim";          // see DetectorNames()
  double min_score = 0.0;                // detections scoring below this are dropped
  std::string benchmark = "MOT17";       // evaluation preprocessing: MOT17 or MOT15
  RunConfig config;
  std::filesystem::path out;
  bool force = false;  // replace a non-empty OUT
  bool video = true;
  std::string video_tracker;     // empty: the first tracker
  bool keep_images = false;      // online: keep OUT/gt/<seq>/img1
  bool breakdown = false;        // metrics by visibility, occluder, lighting, pose
  bool save_detections = false;  // write OUT/detections/<seq>.txt
  bool progress = true;
};

struct TrackerTiming {
  std::string name;
  double seconds = 0;    // wall time in Update over all sequences
  long long frames = 0;  // camera-frames
};

struct RunSummary {
  std::vector<std::string> sequences;
  int frames = 0;             // longest sequence
  double total_seconds = 0;   // the whole run
  double source_seconds = 0;  // rendering or reading
  double detector_seconds = 0;
  std::vector<TrackerTiming> trackers;
  std::filesystem::path report_md;
  std::string video_codec;            // "" without video
  std::string table;                  // the combined table of report.md
  std::vector<std::string> unscored;  // sequences without ground truth (tracked, not scored)
  std::vector<std::string> notes;     // things the user should know (e.g. videos skipped)
};

/// Checks names and OUT before any work (unknown tracker/detector names list the valid ones;
/// a non-empty OUT without force is refused). Throws ldt::InputError.
void CheckRunOptions(const RunOptions& options);

/// Runs everything and moves the results into OUT. Throws ldt::InputError for bad input; then
/// nothing of the run is left in OUT.
RunSummary RunTracking(const RunOptions& options);

}  // namespace ldt::scenarios
