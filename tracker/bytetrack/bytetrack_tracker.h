#pragma once
// ByteTrack (Zhang et al. 2022), a port of the official BYTETracker.update: high-score detections
// are associated first (IoU fused with score), then the remaining tracked tracks take low-score
// detections, unconfirmed tracks take what is left, and new tracks start from confident leftovers.
// Row-for-row equal to ifzhang/ByteTrack yolox/tracker/byte_tracker.py (commit d1bf0191) on the
// goldens in tests/data/peer. Where the reference departs from the paper, the port follows it:
//  - IoU is cython_bbox's (+1 px on widths, heights and intersections; ByteTrackConfig::
//    pixel_inclusive_iou switches it off);
//  - a lost track removed in frame t leaves the lost list only in frame t + 1 (the official update
//    subtracts the removed list before extending it), so it can still be re-found in frame t + 1,
//    and a track once removed and re-found leaves the lost list at once when it is lost again;
//  - a score equal to track_thresh is neither a high nor a low detection.
#include <set>
#include <string>
#include <vector>

#include "tracker/bytetrack/bytetrack_config.h"
#include "tracker/core/tracker.h"
#include "tracker/kalman/xyah_kalman.h"

namespace ldt::tracker {

/// cython_bbox's bbox_overlaps for one pair (the official ByteTrack's IoU): widths, heights and
/// the intersection count pixels inclusively (+1 px each). Boxes in px; result in [0, 1].
double PixelInclusiveIoU(const Box& a, const Box& b);

class ByteTracker : public Tracker {
 public:
  /// Validates `config` (ldt::InputError on a bad value).
  explicit ByteTracker(const ByteTrackConfig& config);
  /// One frame of BYTE association; the image is unused. Reports activated tracked tracks.
  std::vector<Track> Update(const FrameInput& frame) override;
  std::string Name() const override { return "bytetrack"; }
  void Reset() override;

 private:
  enum class TrackState { kNew, kTracked, kLost, kRemoved };
  struct STrack {
    Box box;  // detection box until the filter starts, then the filter's box
    double score = 0.0;
    XyahGaussian gaussian{XyahMean::Zero(), XyahCovariance::Zero()};
    bool has_filter = false;
    bool is_activated = false;
    TrackState state = TrackState::kNew;
    int id = 0;
    int frame_id = 0;  // last frame it was updated
    int start_frame = 0;
    int tracklet_len = 0;
  };
  Box TrackBox(const STrack& t) const;
  void Activate(STrack* t);
  void UpdateTrack(STrack* t, const STrack& det);
  void ReActivate(STrack* t, const STrack& det);
  // lap.lapjv(extend_cost=True, cost_limit=thresh) via SolveAssignment on the extended matrix
  static void LinearAssignment(const std::vector<double>& cost, int rows, int cols, double thresh,
                               std::vector<std::pair<int, int>>* matches,
                               std::vector<int>* unmatched_rows, std::vector<int>* unmatched_cols);
  /// IoU of two boxes under the configured convention (pixel-inclusive or plain).
  double PairIoU(const Box& a, const Box& b) const;
  std::vector<double> IoUDistance(const std::vector<STrack*>& tracks,
                                  const std::vector<STrack>& dets, bool fuse) const;

  // one frame's work: `all` holds copies of the tracked then the lost tracks (n_tracked of the
  // former); the pointer lists point into it or into `fresh` (the frame's new tracks)
  struct FrameWork {
    std::vector<STrack> all;
    int n_tracked = 0;
    std::vector<STrack*> pool, unconfirmed, activated, refound, newly_lost, removed;
    std::vector<STrack> fresh;
  };
  void SplitByScore(const std::vector<Detection>& detections, std::vector<STrack>* high,
                    std::vector<STrack>* low) const;
  void CollectPool(FrameWork* w, size_t num_high);
  void ApplyMatches(const std::vector<std::pair<int, int>>& matches,
                    const std::vector<STrack*>& tracks, const std::vector<STrack>& dets,
                    FrameWork* w);
  std::vector<int> AssociateTracked(const std::vector<STrack>& high, const std::vector<STrack>& low,
                                    FrameWork* w);
  void AssociateUnconfirmed(const std::vector<STrack>& left, FrameWork* w);
  void ExpireLost(FrameWork* w);
  void MergeLists(const FrameWork& w);
  void RemoveDuplicates(std::vector<STrack> tracked, std::vector<STrack> lost);
  std::vector<Track> Report() const;

  ByteTrackConfig config_;
  XyahKalmanFilter filter_;
  std::vector<STrack> tracked_;
  std::vector<STrack> lost_;
  std::set<int> removed_ids_;  // ids of every track removed in an earlier frame (removed_stracks)
  int frame_id_ = 0;
  int next_id_ = 1;
};

}  // namespace ldt::tracker
