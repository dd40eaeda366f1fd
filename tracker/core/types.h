#pragma once
// The data a tracker sees per frame (detections, an optional image) and what it reports (tracks).
#include <vector>

#include "tracker/core/box.h"

namespace cv {
class Mat;
}

namespace ldt::tracker {

/// One detector output in image pixels.
struct Detection {
  Box box;                       // px, MOTChallenge (left, top, width, height)
  double score = 1.0;            // detector confidence in [0, 1]
  int class_id = 1;              // 1 = person (MOTChallenge class id)
  std::vector<float> embedding;  // optional appearance vector (empty when the detector has none)
};

/// One tracker output: a persistent identity and its box in this frame.
struct Track {
  int id = 0;          // >= 1, stable over the life of the track
  Box box;             // px
  double score = 0.0;  // confidence of the detection last associated with it
};

/// Everything a tracker receives for one frame.
struct FrameInput {
  const cv::Mat* image = nullptr;     // BGR 8-bit image of the frame (not owned); may be null
  std::vector<Detection> detections;  // this frame's detections (may be empty)
  int frame_index = 0;                // 0-based frame number within the sequence
};

}  // namespace ldt::tracker
