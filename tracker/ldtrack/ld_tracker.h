#pragma once
// LdTracker: the joint detector-tracker of the paper behind the project's Tracker interface.
// Per frame: SFEN on the image, ITRN on [Z_T^S ; track queries], TrackManager on the outputs.
// It ignores FrameInput::detections (LDTrack detects by itself) and needs FrameInput::image.
#include <torch/torch.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tracker/core/tracker.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/network.h"
#include "tracker/ldtrack/track_manager.h"
#include "tracker/motion/camera_motion.h"

namespace ldt::tracker::ldtrack {

/// Default weights committed with the project (small profile).
std::filesystem::path DefaultWeightsPath();

/// `given` when it is not empty, else DefaultWeightsPath().
std::filesystem::path WeightsOrDefault(const std::filesystem::path& given);

class LdTracker : public Tracker {
 public:
  /// Loads `weights` (+ its JSON). The fields `overrides` sets replace those thresholds of the
  /// JSON; the rest keep the JSON's. `seed` seeds Z_T^S: the same frames and seed give the same
  /// tracks.
  LdTracker(const std::filesystem::path& weights, const torch::Device& device, uint64_t seed = 0,
            const TrackManagementOverrides* overrides = nullptr);
  /// Uses an existing network (tests, training previews).
  LdTracker(LdTrackNet net, const LdTrackConfig& config, const torch::Device& device,
            uint64_t seed = 0);

  std::vector<Track> Update(const FrameInput& frame) override;
  std::string Name() const override { return "ldtrack"; }
  void Reset() override;

  /// LDTrack as a detector: the network without track queries (and the zoomed-crop pass with
  /// tracking.zoom_crop); boxes with p > sigma_cls after NMS at detect_nms_iou, by descending
  /// score, in px of `image`. Does not touch the tracks.
  std::vector<Detection> Detect(const cv::Mat& image);
  /// The raw per-frame outputs for the given track queries (what TrackManager::Step consumes),
  /// boxes in px of `image`, input_px = image width / model.input_width. Advances the noise
  /// generator like Update.
  FrameOutputs Infer(const cv::Mat& image, const std::vector<TrackQuery>& queries);
  /// SFEN on one image (no gradients): the part of a frame's inference that does not depend on
  /// the tracks, so a tuning run can compute it once per frame and reuse it for every threshold.
  Memory Encode(const cv::Mat& image);
  /// Infer from an encoded frame of a `width` x `height` px image (identical outputs to Infer).
  FrameOutputs InferFromMemory(const Memory& memory, int width, int height,
                               const std::vector<TrackQuery>& queries);
  /// SFEN on the centred crop of `image` that tracking.zoom_crop cuts out (no gradients): the
  /// zoomed-crop pass's encoding, so a tuning run can compute it once per frame too. Requires
  /// tracking.zoom_crop > 0.
  Memory EncodeZoomedCrop(const cv::Mat& image);
  /// Whether the frame with index `frame_index` gets the zoomed-crop pass (tracking.zoom_crop >
  /// 0 and frame_index a multiple of tracking.zoom_every).
  bool ZoomsFrame(int frame_index) const;
  /// Whether the frame with index `frame_index` gets the detection-support pass
  /// (tracking.support_iou > 0 and frame_index a multiple of tracking.support_every).
  bool SupportsFrame(int frame_index) const;
  /// `image` as the camera-motion estimate reads it (tracking.motion_compensation): small and
  /// grey, so a tuning run can keep one per frame in place of the image.
  MotionFrame PrepareMotionFrame(const cv::Mat& image) const;
  /// Update from an encoded frame (identical tracks to Update on the image it came from):
  /// `memory` = Encode(image) of a `width` x `height` px image with index `frame_index`, and, in
  /// frames that ZoomsFrame, `crop_memory` = EncodeZoomedCrop(image) (ignored elsewhere), and with
  /// tracking.motion_compensation `motion_frame` = PrepareMotionFrame(image) (ignored without
  /// it). A nullptr where one is needed throws ldt::InputError before any state changes.
  std::vector<Track> UpdateFromMemory(const Memory& memory, int width, int height,
                                      int frame_index = 0, const Memory* crop_memory = nullptr,
                                      const MotionFrame* motion_frame = nullptr);

  const LdTrackConfig& Config() const { return config_; }
  const TrackManager& Manager() const { return manager_; }

 private:
  /// tracking.zoom_crop: the box queries of a pass over `crop_memory` (EncodeZoomedCrop of a
  /// `width` x `height` px image), in px of the image, appended to outputs->boxes (and, with
  /// tracking.support_iou, to outputs->support).
  void AddZoomedCropBoxes(const Memory& crop_memory, int width, int height, FrameOutputs* outputs);
  /// The tracking pass over an encoded frame (the live tracks' queries), and with
  /// tracking.support_iou a detection pass without track queries into its `support`.
  FrameOutputs TrackingOutputs(const Memory& memory, int width, int height, int frame_index);
  /// tracking.motion_compensation: estimates the camera's motion from the last frame into
  /// `frame` (the live tracks' boxes left out of the features) and moves the live tracks by it,
  /// when it moves the frame's centre by at least tracking.motion_min_px (px of the input);
  /// with tracking.motion_soft only the share of the motion beyond that gate.
  void CompensateMotion(const MotionFrame& frame);
  /// One track-management step on `outputs`: the reported tracks.
  std::vector<Track> Step(const FrameOutputs& outputs);

  LdTrackConfig config_;
  LdTrackNet net_{nullptr};
  torch::Device device_;
  uint64_t seed_;
  std::mt19937_64 rng_;
  TrackManager manager_;
  CameraMotionEstimator camera_motion_;
};

}  // namespace ldt::tracker::ldtrack
