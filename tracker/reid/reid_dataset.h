#pragma once
// Person crops with identities for re-identification training, read from MOTChallenge sequences
// (as written by `ldtrack generate`): <seq>/img1/<frame:06d>.jpg and <seq>/gt/gt.txt with rows
// frame,id,left,top,width,height,conf,class,visibility.
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace ldt::tracker {

/// One training crop: BGR 8-bit, resized to crop_height x crop_width, and its identity label
/// (contiguous 0..K-1 over all sequences loaded together).
struct ReidSample {
  cv::Mat crop;
  int identity = 0;
};

struct ReidDatasetConfig {
  int person_class = 1;              // MOTChallenge class id kept (1 = pedestrian)
  double min_visibility = 0.5;       // rows below this visibility are skipped
  double min_height_px = 16.0;       // boxes smaller than this are skipped
  int frame_stride = 1;              // use every n-th frame (consecutive crops are near duplicates)
  int max_samples_per_identity = 0;  // 0 = no limit
  int crop_height = 128;             // px
  int crop_width = 64;               // px
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

/// Loads the crops of every kept gt row of each sequence folder. Identities are keyed by
/// (sequence, id). Throws ldt::InputError naming the file (and line, field) for a missing folder,
/// missing gt.txt, malformed row or unreadable image.
std::vector<ReidSample> LoadMotReidSamples(const std::vector<std::filesystem::path>& sequence_dirs,
                                           const ReidDatasetConfig& config);

}  // namespace ldt::tracker
