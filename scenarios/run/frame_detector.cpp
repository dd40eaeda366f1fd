#include "scenarios/run/frame_detector.h"

#include <algorithm>

#include "common/error.h"
#include "common/text.h"
#include "motchallenge/sequence_folders.h"
#include "tracker/detection/hog_detector.h"
#include "tracker/detection/sim_detector.h"
#include "tracker/ldtrack/ld_tracker.h"
#include "tracker/runtime/compute_device.h"

namespace ldt::scenarios {
namespace {

class SimFrameDetector : public FrameDetector {
 public:
  explicit SimFrameDetector(const tracker::SimDetectorConfig& config) : detector_(config) {}
  std::vector<tracker::Detection> Detect(const SequenceFrame& frame) override {
    return detector_.Detect(frame.truth);
  }

 private:
  tracker::SimDetector detector_;
};

class HogFrameDetector : public FrameDetector {
 public:
  explicit HogFrameDetector(const tracker::HogDetectorConfig& config) : detector_(config) {}
  std::vector<tracker::Detection> Detect(const SequenceFrame& frame) override {
    return detector_.Detect(frame.image);
  }

 private:
  tracker::HogDetector detector_;
};

class LdTrackFrameDetector : public FrameDetector {
 public:
  LdTrackFrameDetector(const RunConfig& config, uint64_t seed)
      : detector_(tracker::ldtrack::WeightsOrDefault(config.trackers.ldtrack_weights),
                  tracker::ComputeDevice(), seed, &config.ldtrack) {}
  std::vector<tracker::Detection> Detect(const SequenceFrame& frame) override {
    return detector_.Detect(frame.image);
  }

 private:
  tracker::ldtrack::LdTracker detector_;
};

// MOTChallenge public detections: each dataset sequence's det/det.txt rows of this frame
class PublicFrameDetector : public FrameDetector {
 public:
  std::vector<tracker::Detection> Detect(const SequenceFrame& frame) override {
    return frame.public_detections;
  }
};

}  // namespace

std::vector<std::string> DetectorNames() {
  return {"sim", "hog", "ldtrack", "public"};
}

bool DetectorNeedsImages(const std::string& name) {
  return name == "hog" || name == "ldtrack";
}

void CheckDetectorOptions(const std::string& name, bool online, double min_score) {
  if (name == "public" && online)
    throw InputError(
        "--detector public reads each sequence's det/det.txt: give --data DIR (a MOTChallenge "
        "folder)");
  if (!(min_score >= 0.0 && min_score <= 1.0))
    throw InputError("--min-score must be in [0, 1], got " + FormatFixed(min_score, 3));
}

void DropDetectionsBelow(double min_score, std::vector<tracker::Detection>* detections) {
  if (!(min_score > 0.0)) return;
  detections->erase(
      std::remove_if(detections->begin(), detections->end(),
                     [&](const tracker::Detection& d) { return d.score < min_score; }),
      detections->end());
}

void CheckDetectorInputs(const std::string& name, const std::vector<SequenceDesc>& sequences,
                         bool online) {
  CheckDetectorOptions(name, online, 0.0);
  for (const SequenceDesc& d : sequences) {
    if (name == "public" && !d.has_detections)
      throw InputError(mot::DetectionsPath(d.dir).string() +
                       ": missing (--detector public reads it)");
    if (name == "sim" && !d.has_ground_truth)
      throw InputError(mot::GroundTruthPath(d.dir).string() +
                       ": missing (--detector sim makes its detections from the ground truth; use "
                       "--detector public for det/det.txt)");
    if (DetectorNeedsImages(name) && !d.has_images)
      throw InputError(d.dir.string() + ": no image folder (img1/): --detector " + name +
                       " runs on the images");
  }
}

std::unique_ptr<FrameDetector> MakeFrameDetector(const std::string& name, const RunConfig& config,
                                                 uint64_t seed) {
  if (name == "sim") {
    tracker::SimDetectorConfig c = config.sim_detector;
    c.seed = seed;
    c.Validate();
    return std::make_unique<SimFrameDetector>(c);
  }
  if (name == "hog") return std::make_unique<HogFrameDetector>(config.hog);
  if (name == "ldtrack") return std::make_unique<LdTrackFrameDetector>(config, seed);
  if (name == "public") return std::make_unique<PublicFrameDetector>();
  const std::string valid = Join(DetectorNames(), ", ");
  throw InputError("unknown detector '" + name + "' (valid detectors: " + valid + ")");
}

}  // namespace ldt::scenarios
