#pragma once
// The detection sources of `ldtrack run`: "sim" (SimDetector on the simulator's ground truth),
// "hog" (OpenCV's HOG people detector on the image), "ldtrack" (the LDTrack network without
// track queries, with the committed weights).
#include <memory>
#include <string>
#include <vector>

#include "scenarios/run/frame_source.h"
#include "scenarios/run/run_config.h"
#include "tracker/core/types.h"

namespace ldt::scenarios {

class FrameDetector {
 public:
  virtual ~FrameDetector() = default;
  /// Detections (px) of one sequence frame.
  virtual std::vector<tracker::Detection> Detect(const SequenceFrame& frame) = 0;
};

/// Names MakeFrameDetector accepts, in message order.
std::vector<std::string> DetectorNames();

/// Builds detector `name`; `seed` is the scenario seed (SimDetector, LDTrack's noise). Throws
/// ldt::InputError listing the valid names for an unknown name.
std::unique_ptr<FrameDetector> MakeFrameDetector(const std::string& name, const RunConfig& config, uint64_t seed);

}  // namespace ldt::scenarios
