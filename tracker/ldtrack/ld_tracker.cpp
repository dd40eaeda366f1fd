#include "tracker/ldtrack/ld_tracker.h"

#include <algorithm>

#include "common/error.h"
#include "tracker/core/greedy_nms.h"
#include "tracker/ldtrack/box_ops.h"
#include "tracker/ldtrack/weights.h"
#include "tracker/ldtrack/zoom_crop.h"

namespace ldt::tracker::ldtrack {
namespace {

std::vector<QueryOutput> ToOutputs(const torch::Tensor& scores, const torch::Tensor& boxes,
                                   const torch::Tensor& embeddings, int width, int height) {
  auto s = scores.to(torch::kCPU).contiguous();
  auto b = boxes.to(torch::kCPU).contiguous();
  auto e = embeddings.to(torch::kCPU).contiguous();
  const int64_t n = s.size(0), d = e.size(1);
  std::vector<QueryOutput> out(n);
  for (int64_t i = 0; i < n; ++i) {
    out[i].score = s.data_ptr<float>()[i];
    out[i].box = NormalisedBoxToPixels(b.data_ptr<float>() + 4 * i, width, height);  // clipped
    const float* row = e.data_ptr<float>() + d * i;
    out[i].embedding.assign(row, row + d);
  }
  return out;
}

}  // namespace

std::filesystem::path DefaultWeightsPath() {
#ifdef LDTRACK_SOURCE_ROOT_DIR
  return std::filesystem::path(LDTRACK_SOURCE_ROOT_DIR) / "tracker/ldtrack/weights/small.pt";
#else
  return "tracker/ldtrack/weights/small.pt";
#endif
}

std::filesystem::path WeightsOrDefault(const std::filesystem::path& given) {
  return given.empty() ? DefaultWeightsPath() : given;
}

LdTracker::LdTracker(const std::filesystem::path& weights, const torch::Device& device,
                     uint64_t seed, const TrackManagementOverrides* overrides)
    : device_(device), seed_(seed), rng_(seed), manager_(TrackManagementConfig{}) {
  LoadedModel model = LoadWeights(weights, device);
  config_ = model.config;
  if (overrides != nullptr) config_.tracking = overrides->ApplyTo(config_.tracking);
  config_.Validate();
  net_ = model.net;
  manager_ = TrackManager(config_.tracking);
}

LdTracker::LdTracker(LdTrackNet net, const LdTrackConfig& config, const torch::Device& device,
                     uint64_t seed)
    : config_(config),
      net_(net),
      device_(device),
      seed_(seed),
      rng_(seed),
      manager_(config.tracking) {
  config_.Validate();
  net_->eval();
}

void LdTracker::Reset() {
  manager_.Reset();
  camera_motion_.Reset();
  rng_.seed(seed_);
}

MotionFrame LdTracker::PrepareMotionFrame(const cv::Mat& image) const {
  return camera_motion_.Prepare(image);
}

void LdTracker::CompensateMotion(const MotionFrame& frame) {
  std::vector<Box> tracked;
  for (const TrackQuery& t : manager_.Queries()) tracked.push_back(t.box);
  const ImageMotion motion = camera_motion_.Next(frame, tracked);
  const double input_px = static_cast<double>(frame.frame_width) / config_.model.input_width;
  const double gate = config_.tracking.motion_min_px * input_px;
  const double shift = motion.CentreShift(frame.frame_width, frame.frame_height);
  if (shift < gate) return;
  // motion_soft: the share beyond the gate (all of it at gate 0, or when the centre stays put)
  const double share = shift > 0.0 ? (shift - gate) / shift : 1.0;
  manager_.CompensateMotion(config_.tracking.motion_soft != 0 ? motion.Blend(share) : motion,
                            frame.frame_width, frame.frame_height);
}

FrameOutputs LdTracker::Infer(const cv::Mat& image, const std::vector<TrackQuery>& queries) {
  return InferFromMemory(Encode(image), image.cols, image.rows, queries);
}

Memory LdTracker::Encode(const cv::Mat& image) {
  torch::NoGradGuard no_grad;
  return net_->Encode(net_->Preprocess(image, device_));
}

Memory LdTracker::EncodeZoomedCrop(const cv::Mat& image) {
  LDT_CHECK(config_.tracking.zoom_crop > 0.0, "EncodeZoomedCrop needs tracking.zoom_crop > 0");
  const CropRect crop = CentredCrop(image.cols, image.rows, config_.tracking.zoom_crop);
  // a view into the frame: the input resize reads it in place
  return Encode(image(cv::Rect(crop.left, crop.top, crop.width, crop.height)));
}

bool LdTracker::ZoomsFrame(int frame_index) const {
  return config_.tracking.zoom_crop > 0.0 && frame_index % config_.tracking.zoom_every == 0;
}

bool LdTracker::SupportsFrame(int frame_index) const {
  const int every = config_.tracking.support_every;
  return config_.tracking.support_iou > 0.0 && frame_index % every == 0;
}

std::vector<Track> LdTracker::UpdateFromMemory(const Memory& memory, int width, int height,
                                               int frame_index, const Memory* crop_memory,
                                               const MotionFrame* motion_frame) {
  const bool zoom = ZoomsFrame(frame_index);
  if (zoom && crop_memory == nullptr) {
    throw InputError("ldtrack: tracking.zoom_crop detects in a crop of frame " +
                     std::to_string(frame_index) +
                     ", and no encoding of that crop was given (EncodeZoomedCrop)");
  }
  if (config_.tracking.motion_compensation != 0) {
    if (motion_frame == nullptr) {
      throw InputError(
          "ldtrack: tracking.motion_compensation moves the tracks by the camera's "
          "motion into frame " +
          std::to_string(frame_index) + ", and that frame was not given (PrepareMotionFrame)");
    }
    CompensateMotion(*motion_frame);
  }
  FrameOutputs outputs = TrackingOutputs(memory, width, height, frame_index);
  if (zoom) AddZoomedCropBoxes(*crop_memory, width, height, &outputs);
  return Step(outputs);
}

FrameOutputs LdTracker::TrackingOutputs(const Memory& memory, int width, int height,
                                        int frame_index) {
  FrameOutputs outputs = InferFromMemory(memory, width, height, manager_.Queries());
  outputs.support_skipped = !SupportsFrame(frame_index);
  if (!outputs.support_skipped) outputs.support = InferFromMemory(memory, width, height, {}).boxes;
  return outputs;
}

std::vector<Track> LdTracker::Step(const FrameOutputs& outputs) {
  std::vector<Track> tracks;
  for (const ManagedTrack& t : manager_.Step(outputs)) tracks.push_back({t.id, t.box, t.score});
  return tracks;
}

FrameOutputs LdTracker::InferFromMemory(const Memory& memory, int width, int height,
                                        const std::vector<TrackQuery>& queries) {
  // track queries: embedding and last box (normalised cxcywh) of every live track
  TrackQueries tq = net_->NoTracks(device_);
  if (!queries.empty()) {
    // (the boxes are NormalisedBoxToPixels outputs, clipped to the image; training feeds its track
    // queries the same way: ClipTrackReferenceBoxes)
    const int64_t d = config_.model.hidden_dim, n = static_cast<int64_t>(queries.size());
    auto emb = torch::empty({1, n, d});
    std::vector<Box> boxes;
    boxes.reserve(queries.size());
    for (int64_t i = 0; i < n; ++i) {
      const TrackQuery& q = queries[i];
      LDT_CHECK(static_cast<int64_t>(q.embedding.size()) == d,
                "track " << q.id << " embedding has " << q.embedding.size() << " values");
      std::copy(q.embedding.begin(), q.embedding.end(), emb.data_ptr<float>() + i * d);
      boxes.push_back(ReferenceBox(q, config_.tracking.motion_prior));
    }
    tq.embeddings = emb.to(device_);
    tq.boxes = TrackReferenceBoxes(boxes, width, height).unsqueeze(0).to(device_);
  }
  FramePrediction p = net_->InferFromMemory(memory, tq, rng_);
  FrameOutputs out;
  out.boxes = ToOutputs(p.box_scores, p.boxes, p.box_embeddings, width, height);
  out.tracks = ToOutputs(p.track_scores, p.track_boxes, p.track_embeddings, width, height);
  out.input_px = static_cast<double>(width) / config_.model.input_width;
  return out;
}

std::vector<Track> LdTracker::Update(const FrameInput& frame) {
  if (frame.image == nullptr || frame.image->empty()) {
    throw InputError("ldtrack tracker: frame " + std::to_string(frame.frame_index) +
                     " has no image (LDTrack tracks from RGB images)");
  }
  const int width = frame.image->cols, height = frame.image->rows;
  if (config_.tracking.motion_compensation != 0)
    CompensateMotion(camera_motion_.Prepare(*frame.image));
  FrameOutputs outputs = TrackingOutputs(Encode(*frame.image), width, height, frame.frame_index);
  if (ZoomsFrame(frame.frame_index))
    AddZoomedCropBoxes(EncodeZoomedCrop(*frame.image), width, height, &outputs);
  return Step(outputs);
}

void LdTracker::AddZoomedCropBoxes(const Memory& crop_memory, int width, int height,
                                   FrameOutputs* outputs) {
  const CropRect crop = CentredCrop(width, height, config_.tracking.zoom_crop);
  FrameOutputs zoomed = InferFromMemory(crop_memory, crop.width, crop.height, {});
  constexpr double kEdgePx = 2.0;  // boxes this near the crop's sides are cut by it
  for (QueryOutput& q :
       CropBoxesInFrame(std::move(zoomed.boxes), crop, kEdgePx, config_.tracking.zoom_sigma)) {
    if (config_.tracking.support_iou > 0.0 && !outputs->support_skipped)
      outputs->support.push_back(q);  // a detection too
    outputs->boxes.push_back(std::move(q));
  }
}

std::vector<Detection> LdTracker::Detect(const cv::Mat& image) {
  FrameOutputs outputs = Infer(image, {});
  if (config_.tracking.zoom_crop > 0.0)
    AddZoomedCropBoxes(EncodeZoomedCrop(image), image.cols, image.rows, &outputs);
  std::vector<Box> boxes;
  std::vector<double> scores;
  std::vector<const QueryOutput*> candidates;
  for (const QueryOutput& q : outputs.boxes) {
    if (!(q.score > config_.tracking.sigma_cls)) continue;
    candidates.push_back(&q);
    boxes.push_back(q.box);
    scores.push_back(q.score);
  }
  std::vector<Detection> detections;
  for (size_t k : GreedyNms(boxes, scores, config_.tracking.detect_nms_iou)) {
    const QueryOutput& q = *candidates[k];
    Detection d;
    d.box = q.box;
    d.score = q.score;
    d.class_id = 1;
    d.embedding = q.embedding;
    detections.push_back(std::move(d));
  }
  return detections;
}

}  // namespace ldt::tracker::ldtrack
