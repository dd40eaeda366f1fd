#include "scenarios/tune/tune_cache.h"

#include <algorithm>
#include <chrono>

#include "common/error.h"
#include "common/progress_bar.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/run/frame_detector.h"
#include "tracker/reid/embedder_factory.h"

namespace ldt::scenarios {
namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// every frame of `source` through the detector (and the embedder), kept for the grid points
CachedScenario CaptureSource(FrameSource* source, const RunConfig& config, const CaptureOptions& o,
                             const std::filesystem::path& gt_root) {
  CachedScenario c;
  c.name = source->ScenarioName();
  c.seed = source->Seed();
  c.gt_root = gt_root;
  std::unique_ptr<FrameDetector> detector = MakeFrameDetector(o.detector, config, source->Seed());
  std::unique_ptr<tracker::Embedder> embedder;
  if (o.embed) embedder = tracker::MakeEmbedder(config.trackers.deepsort.reid_weights);
  int frames = 0;
  for (const SequenceDesc& d : source->Sequences()) {
    c.sequences.emplace_back();
    c.sequences.back().desc = d;
    frames = std::max(frames, d.length);
  }
  ProgressBar bar("capture " + c.name, frames, "frames/s");
  for (int frame = 1; frame <= frames; ++frame) {
    auto start = Clock::now();
    const std::vector<SequenceFrame> views = source->Frame(frame);
    c.source_seconds += Since(start);
    start = Clock::now();
    for (size_t s = 0; s < c.sequences.size(); ++s) {
      CachedSequence& seq = c.sequences[s];
      if (frame > seq.desc.length) continue;
      std::vector<tracker::Detection> dets = detector->Detect(views[s]);
      DropDetectionsBelow(o.min_score, &dets);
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

}  // namespace

CachedScenario CaptureScenario(const ScenarioSpec& spec, const RunConfig& config,
                               const CaptureOptions& o, const std::filesystem::path& gt_root) {
  std::unique_ptr<FrameSource> source = MakeOnlineSource(spec, gt_root, false);
  CheckDetectorInputs(o.detector, source->Sequences(), true);
  return CaptureSource(source.get(), config, o, gt_root);
}

CachedScenario CaptureDataset(const std::filesystem::path& dir, int max_frames,
                              const std::vector<std::string>& cameras, const RunConfig& config,
                              const CaptureOptions& o, const std::filesystem::path& gt_root) {
  std::unique_ptr<FrameSource> source =
      MakeDatasetSource(dir, max_frames, cameras, std::nullopt, gt_root);
  CheckDetectorInputs(o.detector, source->Sequences(), false);
  for (const SequenceDesc& d : source->Sequences()) {
    if (!d.has_ground_truth)
      throw InputError(mot::GroundTruthPath(d.dir).string() +
                       ": missing (tune scores every sequence)");
    if ((o.keep_images || o.embed) && !d.has_images)
      throw InputError(d.dir.string() +
                       ": no image folder (img1/): the tuned tracker reads the images");
  }
  return CaptureSource(source.get(), config, o, gt_root);
}

}  // namespace ldt::scenarios
