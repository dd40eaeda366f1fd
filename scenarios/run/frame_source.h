#pragma once
// Where `ldtrack run` gets its frames: rendered online from a scenario, or read from a dataset
// written by `ldtrack generate`. Either way each step yields, per camera sequence, the BGR image
// and the ground truth a SimDetector needs; the ground truth files of the run come from the same
// source (online: the dataset writer of `ldtrack generate`, so both give identical gt.txt).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "scenarios/scenario/scenario_spec.h"
#include "tracker/detection/sim_detector.h"

namespace ldt::scenarios {

/// One camera sequence of the run.
struct SequenceDesc {
  std::string name;    // "<scenario>-<camera>"
  std::string camera;  // camera name (part of the SimDetector seed)
  int length = 0;      // frames
  double fps = 30;
  int width = 640, height = 480;  // px
  std::filesystem::path dir;      // dataset: the sequence folder (empty online), for messages
  bool has_images = true;         // frames come with images (dataset: img1/ exists)
  bool has_ground_truth = true;   // dataset: gt/gt.txt exists (else the sequence is not scored)
  bool has_detections = false;    // dataset: det/det.txt exists (the `public` detector)
};

/// One sequence at one frame.
struct SequenceFrame {
  cv::Mat image;              // BGR 8-bit
  tracker::SimFrame truth;    // every person in view (distractors included), rounded as in gt files
  std::vector<int> gt_class;  // per truth object: 1 = pedestrian, 8 = distractor
  std::vector<tracker::Detection> public_detections;  // dataset: this frame's det/det.txt rows (px)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const std::vector<SequenceDesc>& Sequences() const = 0;
  /// Scenario name and seed of the frames (the seed feeds the SimDetector).
  virtual std::string ScenarioName() const = 0;
  virtual uint64_t Seed() const = 0;
  /// Frames of sequence k at frame `frame` (1-based, <= that sequence's length). Frames are asked
  /// for in increasing order; all sequences of one frame together.
  virtual std::vector<SequenceFrame> Frame(int frame) = 0;
  /// Writes <gt_root>/<seq>/gt/gt.txt, gt/extra.csv and seqinfo.ini of every sequence (after the
  /// last frame).
  virtual void FinishGroundTruth() = 0;
  /// "online" or "data <dir>".
  virtual std::string Description() const = 0;
};

/// Renders `spec` (validated) online; ground truth goes to <gt_root>/<seq>/ through the dataset
/// writer (images there too when keep_images).
std::unique_ptr<FrameSource> MakeOnlineSource(const ScenarioSpec& spec,
                                              const std::filesystem::path& gt_root,
                                              bool keep_images);

/// Reads a dataset folder: one MOTChallenge sequence folder (seqinfo.ini; optional img1/,
/// gt/gt.txt, gt/extra.csv, det/det.txt) or a split folder holding such folders, as written by
/// `ldtrack generate` or as MOTChallenge ships them: first `max_frames` frames (0 = all), the
/// sequences of `cameras` only (empty = all). `seed` overrides the seed recorded in
/// <dir>/generate.json. Throws ldt::InputError naming the folder or file (with line) when it is
/// missing or malformed.
std::unique_ptr<FrameSource> MakeDatasetSource(const std::filesystem::path& dir, int max_frames,
                                               const std::vector<std::string>& cameras,
                                               std::optional<uint64_t> seed,
                                               const std::filesystem::path& gt_root);

}  // namespace ldt::scenarios
