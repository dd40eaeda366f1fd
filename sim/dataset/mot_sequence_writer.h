#pragma once
// Writes one camera's sequence in MOTChallenge layout, resumably:
//   <dir>/img1/000001.jpg ...            one JPEG per frame, each written atomically
//   <dir>/gt/gt.txt                      frame,id,left,top,width,height,conf,class,visibility
//   <dir>/gt/extra.csv                   per person per frame: visible box, occluder, lighting,
//                                        pose, distance (the breakdown attributes), and what the
//                                        final image shows of the person: luminance,
//                                        background_luminance, contrast, noise (grey levels,
//                                        sim/ground_truth/image_appearance.h; 0 without pixels)
//   <dir>/gt/camera.csv                  per frame intrinsics and the optical frame's pose
//   <dir>/annotations.coco.json          COCO-style images + annotations with track ids
//   <dir>/seqinfo.ini                    written last: its presence marks a finished sequence
// While running, <dir>/.progress.jsonl logs one JSON record per finished frame; Resume() reads
// it back, so an interrupted run continues where it stopped and finishes with identical files.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/dataset/frame_record.h"

namespace ldt::sim {

struct SequenceInfo {
  std::string name;  // "<scenario>-<camera>"
  double frame_rate = 30;
  int length = 0;  // frames the finished sequence will have
  int width = 640, height = 480;
};

struct GtRules {
  double min_visibility = 0.1;  // below: distractor row (class 8, conf 0)
  int jpeg_quality = 95;
};

/// The extra.csv columns luminance,background_luminance,contrast,noise of one person ("%.2f" x 3,
/// "%.3f"; zeros for a person without visible pixels).
std::string AppearanceColumns(const ImageAppearance& appearance);

class MotSequenceWriter {
 public:
  /// Prepares <dir> (creating folders). Nothing is read or removed.
  MotSequenceWriter(std::filesystem::path dir, SequenceInfo info, GtRules rules);

  /// Reads the progress log of an interrupted run; keeps at most `max_frames` consecutive
  /// finished frames from frame 1 whose image exists and returns how many (0 if none). Later, torn
  /// or partial entries are dropped.
  int Resume(int max_frames = 1 << 30);

  /// Writes frame `record.frame` (must be the next frame): its image and progress entry.
  void WriteFrame(const cv::Mat& bgr, const FrameRecord& record);

  /// Writes the ground-truth files and seqinfo.ini atomically (the progress log stays until
  /// RemoveProgressLog, so a run interrupted between cameras can still resume).
  void Finish();

  /// Removes the progress log of a finished sequence.
  void RemoveProgressLog();

  /// True when <dir>/seqinfo.ini exists (a finished sequence).
  static bool IsFinished(const std::filesystem::path& dir);

  /// The gt.txt text for `records` under `rules` (exposed for tests).
  static std::string GtText(const std::vector<FrameRecord>& records, const GtRules& rules);

 private:
  std::filesystem::path dir_;
  SequenceInfo info_;
  GtRules rules_;
  std::vector<FrameRecord> records_;
};

}  // namespace ldt::sim
