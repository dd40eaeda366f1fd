#pragma once
// What `ldtrack tune` computes once per scenario and reuses for every grid point: the rendered
// frames' ground truth (written to <cache>/gt/<seq>/ for the evaluator), the detector's output per
// camera-frame (with DeepSORT's appearance embeddings already attached, so the re-ID CNN does not
// run again), and for LDTrack, which detects by itself, the encoded frames (SFEN's H_T: the
// network part that does not depend on the tracks; the decoder and the track manager re-run,
// because the track queries they see change with the thresholds).
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "scenarios/run/frame_source.h"
#include "scenarios/run/run_config.h"
#include "scenarios/scenario/scenario_spec.h"
#include "tracker/core/types.h"
#include "tracker/ldtrack/network.h"
#include "tracker/motion/camera_motion.h"

namespace ldt::scenarios {

/// One camera sequence, frame by frame.
struct CachedSequence {
  SequenceDesc desc;
  std::vector<std::vector<tracker::Detection>> detections;  // [frame][detection], px
  std::vector<cv::Mat> images;                              // [frame] BGR, only when kept
  std::vector<tracker::ldtrack::Memory> memories;           // [frame] LDTrack's SFEN output H_T
  // [frame] SFEN on the zoomed crop (tracking.zoom_crop): undefined tokens in frames no grid
  // point zooms, and empty without the crop
  std::vector<tracker::ldtrack::Memory> crop_memories;
  // [frame] the frame as the camera-motion estimate reads it (LdTracker::PrepareMotionFrame:
  // grey, 160 px wide), for the grid points with tracking.motion_compensation
  std::vector<tracker::MotionFrame> motion_frames;
};

/// One scenario's cached inputs.
struct CachedScenario {
  std::string name;
  uint64_t seed = 0;
  std::filesystem::path gt_root;  // <gt_root>/<seq>/gt/gt.txt, seqinfo.ini
  std::vector<CachedSequence> sequences;
  double source_seconds = 0;    // rendering
  double detector_seconds = 0;  // detector (+ embeddings)
};

/// What to capture.
struct CaptureOptions {
  std::string detector = "sim";  // see DetectorNames()
  bool keep_images = false;      // the tracker reads images (ldtrack)
  bool embed = false;  // attach DeepSORT embeddings (config.trackers.deepsort.reid_weights)
  bool progress = false;
  double min_score = 0.0;  // detections scoring below this are dropped
};

/// Renders `spec` online, runs the detector on every camera-frame and keeps the results; ground
/// truth goes to `gt_root`. Throws ldt::InputError for a bad detector name or config.
CachedScenario CaptureScenario(const ScenarioSpec& spec, const RunConfig& config,
                               const CaptureOptions& options, const std::filesystem::path& gt_root);

/// The same for a dataset folder (MakeDatasetSource: `ldtrack generate` output or a MOTChallenge
/// folder, e.g. with det/det.txt for the `public` detector). Every sequence needs gt/gt.txt (the
/// grid is scored) and images where the detector or tracker reads them; throws ldt::InputError
/// naming the file or folder otherwise.
CachedScenario CaptureDataset(const std::filesystem::path& dir, int max_frames,
                              const std::vector<std::string>& cameras, const RunConfig& config,
                              const CaptureOptions& options, const std::filesystem::path& gt_root);

}  // namespace ldt::scenarios
