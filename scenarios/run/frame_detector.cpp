#include "scenarios/run/frame_detector.h"

#include "common/error.h"
#include "common/text.h"
#include "tracker/detection/hog_detector.h"
#include "tracker/detection/sim_detector.h"
#include "tracker/ldtrack/ld_tracker.h"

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
      : detector_(tracker::ldtrack::WeightsOrDefault(config.trackers.ldtrack_weights), torch::kCPU, seed,
                  &config.ldtrack) {}
  std::vector<tracker::Detection> Detect(const SequenceFrame& frame) override {
    return detector_.Detect(frame.image);
  }

 private:
  tracker::ldtrack::LdTracker detector_;
};

}  // namespace

std::vector<std::string> DetectorNames() { return {"sim", "hog", "ldtrack"}; }

std::unique_ptr<FrameDetector> MakeFrameDetector(const std::string& name, const RunConfig& config, uint64_t seed) {
  if (name == "sim") {
    tracker::SimDetectorConfig c = config.sim_detector;
    c.seed = seed;
    c.Validate();
    return std::make_unique<SimFrameDetector>(c);
  }
  if (name == "hog") return std::make_unique<HogFrameDetector>(config.hog);
  if (name == "ldtrack") return std::make_unique<LdTrackFrameDetector>(config, seed);
  const std::string valid = Join(DetectorNames(), ", ");
  throw InputError("unknown detector '" + name + "' (valid detectors: " + valid + ")");
}

}  // namespace ldt::scenarios
