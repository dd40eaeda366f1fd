#pragma once
// The detection sources of `ldtrack run`: "sim" (SimDetector on the simulator's ground truth),
// "hog" (OpenCV's HOG people detector on the image), "ldtrack" (the LDTrack network without
// track queries, with the committed weights), "public" (a dataset's det/det.txt, as MOTChallenge
// ships its public detections, or any detector's output in that format).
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

/// Whether detector `name` runs on the images (hog, ldtrack).
bool DetectorNeedsImages(const std::string& name);

/// Refuses --detector public without a dataset (online = the frames are rendered), and a
/// min_score outside [0, 1]. Throws ldt::InputError naming the flag.
void CheckDetectorOptions(const std::string& name, bool online, double min_score);

/// Drops the detections scoring below `min_score` (none when it is 0), keeping the order.
void DropDetectionsBelow(double min_score, std::vector<tracker::Detection>* detections);

/// Checks that every sequence has what detector `name` reads (public: det/det.txt and a dataset
/// source; sim: gt/gt.txt; hog, ldtrack: images). Throws ldt::InputError naming the file or folder.
void CheckDetectorInputs(const std::string& name, const std::vector<SequenceDesc>& sequences,
                         bool online);

/// Builds detector `name`; `seed` is the scenario seed (SimDetector, LDTrack's noise). Throws
/// ldt::InputError listing the valid names for an unknown name.
std::unique_ptr<FrameDetector> MakeFrameDetector(const std::string& name, const RunConfig& config,
                                                 uint64_t seed);

}  // namespace ldt::scenarios
