#pragma once
// Appearance embedders: one vector per box of an image, for DeepSORT's cosine distance.
#include <string>
#include <vector>

#include "tracker/core/box.h"

namespace cv {
class Mat;
}

namespace ldt::tracker {

class Embedder {
 public:
  virtual ~Embedder() = default;
  /// One L2-normalised vector of Dimension() floats per box (px, clipped to the image) of a BGR
  /// 8-bit image; a box with no pixels inside the image gives an all-zero vector.
  virtual std::vector<std::vector<float>> Embed(const cv::Mat& image,
                                                const std::vector<Box>& boxes) = 0;
  /// Length of each embedding.
  virtual int Dimension() const = 0;
  /// Short name for reports ("color_histogram", "reid_net").
  virtual std::string Name() const = 0;
};

}  // namespace ldt::tracker
