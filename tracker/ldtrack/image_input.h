#pragma once
// The one conversion of a camera image into LDTrack's network input, shared by training
// (mot_data.cpp, with augmentation) and inference (LdTrackNet::Preprocess, without), so the two
// cannot drift apart.
#include <torch/types.h>

#include <opencv2/core.hpp>
#include <optional>

namespace ldt::tracker::ldtrack {

/// Training-time augmentation of one image.
struct ImageAugmentation {
  bool flip = false;        ///< mirror left-right (after resizing)
  double brightness = 1.0;  ///< scale of the [0, 1] intensities, after the contrast change
  double contrast = 1.0;    ///< scale of the intensities around the image's mean
};

/// The network input for a BGR 8-bit image: resized to width x height pixels (INTER_AREA), RGB
/// scaled to [0, 1], with `augmentation` (if any: flip, then contrast around the mean and
/// brightness, clamped to [0, 1]), normalised by the ImageNet mean and standard deviation.
/// Returns a float32 tensor [1, 3, height, width] on the CPU, channels-last in memory. Throws
/// ldt::InternalError for an empty or non-BGR image.
torch::Tensor ImageToInput(const cv::Mat& bgr, int width, int height,
                           const std::optional<ImageAugmentation>& augmentation = std::nullopt);

}  // namespace ldt::tracker::ldtrack
