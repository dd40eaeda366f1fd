#include "scenarios/tune/tune_cache.h"

#include <chrono>

#include "common/progress_bar.h"
#include "scenarios/run/frame_detector.h"
#include "tracker/reid/embedder_factory.h"

namespace ldt::scenarios {
namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

CachedScenario CaptureScenario(const ScenarioSpec& spec, const RunConfig& config, const CaptureOptions& o,
                               const std::filesystem::path& gt_root) {
  CachedScenario c;
  c.name = spec.name;
  c.seed = spec.seed;
  c.gt_root = gt_root;
  std::unique_ptr<FrameSource> source = MakeOnlineSource(spec, gt_root, false);
  std::unique_ptr<FrameDetector> detector = MakeFrameDetector(o.detector, config, source->Seed());
  std::unique_ptr<tracker::Embedder> embedder;
  if (o.embed) embedder = tracker::MakeEmbedder(config.trackers.deepsort.reid_weights);
  int frames = 0;
  for (const SequenceDesc& d : source->Sequences()) {
    c.sequences.emplace_back();
    c.sequences.back().desc = d;
    frames = std::max(frames, d.length);
  }
  ProgressBar bar("capture " + spec.name, frames, "frames/s");
  for (int frame = 1; frame <= frames; ++frame) {
    auto start = Clock::now();
    const std::vector<SequenceFrame> views = source->Frame(frame);
    c.source_seconds += Since(start);
    start = Clock::now();
    for (size_t s = 0; s < c.sequences.size(); ++s) {
      CachedSequence& seq = c.sequences[s];
      if (frame > seq.desc.length) continue;
      std::vector<tracker::Detection> dets = detector->Detect(views[s]);
      if (embedder) {
        std::vector<tracker::Box> boxes;
        for (const auto& d : dets) boxes.push_back(d.box);
        const auto vectors = embedder->Embed(views[s].image, boxes);
        for (size_t i = 0; i < dets.size(); ++i) dets[i].embedding = vectors[i];
      }
      seq.detections.push_back(std::move(dets));
      if (o.keep_images) seq.images.push_back(views[s].image.clone());
    }
    c.detector_seconds += Since(start);
    if (o.progress) bar.Update(frame, "");
  }
  if (o.progress) bar.Finish();
  source->FinishGroundTruth();
  return c;
}

}  // namespace ldt::scenarios
