#pragma once
// Training data for LDTrack: MOTChallenge sequences as written by `ldtrack generate`
// (SEQ/seqinfo.ini, SEQ/img1/000001.jpg..., SEQ/gt/gt.txt with rows
// frame,id,left,top,width,height,conf,class,visibility; class-1 rows with conf != 0 are people),
// frame pairs (T-1, T) with a random gap, photometric jitter, and a synthetic source (bright
// rectangles on a dark background) for smoke tests.
#include <torch/torch.h>

#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/core/box.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/set_loss.h"

namespace ldt::tracker::ldtrack {

/// One ground-truth person in one frame (px).
struct GtPerson {
  int id = 0;
  Box box;
  double visibility = 1.0;
};

/// A MOTChallenge sequence on disk.
struct MotSequence {
  std::string name;
  std::filesystem::path image_dir;
  std::string image_ext = ".jpg";
  int width = 0, height = 0, length = 0;
  std::map<int, std::vector<GtPerson>> frames;  // 1-based frame -> people
  /// Path of 1-based frame `frame`.
  std::filesystem::path ImagePath(int frame) const;
};

/// Reads SEQ/seqinfo.ini and SEQ/gt/gt.txt. InputError naming file and line on bad content.
MotSequence LoadMotSequence(const std::filesystem::path& folder);

/// Each entry of `roots` is a sequence folder (has gt/gt.txt) or a folder of sequence folders.
/// InputError if a root does not exist or no sequence is found.
std::vector<MotSequence> FindMotSequences(const std::vector<std::filesystem::path>& roots);

/// One training frame at the network's input size.
struct TrainingFrame {
  torch::Tensor image;   // [1, 3, H, W] ImageToInput with the pair's augmentation
  FrameTargets targets;  // normalised cxcywh boxes + ids
};

/// The frame pair (T-1, T) of one training sample.
struct TrainingPair {
  TrainingFrame previous;
  TrainingFrame current;
};

/// A source of training pairs.
class PairSource {
 public:
  virtual ~PairSource() = default;
  /// Draws one pair using `rng` (the only source of randomness).
  virtual TrainingPair Sample(std::mt19937_64& rng) = 0;
};

/// True when two of `people` with visibility >= min_visibility have boxes overlapping at IoU >=
/// min_iou (the frames train.overlap_weight draws more often).
bool HasOverlappingPeople(const std::vector<GtPerson>& people, double min_visibility,
                          double min_iou);

/// Pairs from MOTChallenge sequences: a sequence by length, a gap in [min_gap, max_gap], frame T
/// (with train.overlap_weight > 0: frame T from every sequence's frames 2.. at once, a frame where
/// people overlap with weight 1 + overlap_weight, then the gap, at most T - 1); a shared
/// horizontal flip, a shared zoom-in crop for train.crop_prob of the pairs (none drawn when it is
/// 0, so runs without it draw the same numbers as before it existed), and independent
/// brightness/contrast jitter per frame.
class MotPairSource : public PairSource {
 public:
  MotPairSource(std::vector<MotSequence> sequences, const LdTrackConfig& config);
  TrainingPair Sample(std::mt19937_64& rng) override;
  int64_t FrameCount() const { return total_frames_; }
  /// With train.overlap_weight > 0: how many candidate frames T count as overlap frames (0 off).
  int64_t OverlapFrameCount() const { return overlap_frames_; }

 private:
  std::vector<MotSequence> sequences_;
  LdTrackConfig config_;
  int64_t total_frames_ = 0;
  // overlap_weight > 0 only: the candidate frames T (sequence index, frame) and the cumulative
  // sampling weight up to and including each
  std::vector<std::pair<size_t, int>> weighted_frames_;
  std::vector<double> cumulative_weight_;
  int64_t overlap_frames_ = 0;
};

/// Synthetic pairs: 1-4 bright rectangles ("people") moving a few px between the frames on a
/// dark textured background, with global brightness changes.
class SyntheticPairSource : public PairSource {
 public:
  explicit SyntheticPairSource(const LdTrackConfig& config);
  TrainingPair Sample(std::mt19937_64& rng) override;

 private:
  LdTrackConfig config_;
};

/// A crop window in fractions of the frame: left, top and the side scale (width and height alike).
struct CropWindow {
  double left = 0.0, top = 0.0, scale = 1.0;
};

/// The part of `bgr` inside `window` (px rounded to whole pixels, at least 2 x 2) and `people`
/// moved into it; a person's visibility is multiplied by the share of its box inside the window
/// (0 when outside). The image is a view of `bgr`, not a copy.
std::pair<cv::Mat, std::vector<GtPerson>> CropToWindow(const cv::Mat& bgr,
                                                       const std::vector<GtPerson>& people,
                                                       const CropWindow& window);

/// BGR image + px people -> TrainingFrame at the profile's input size (flip: mirror x).
TrainingFrame MakeTrainingFrame(const cv::Mat& bgr, const std::vector<GtPerson>& people,
                                const LdTrackConfig& config, bool flip, double brightness,
                                double contrast);

}  // namespace ldt::tracker::ldtrack
