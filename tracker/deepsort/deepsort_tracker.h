#pragma once
// DeepSORT (Wojke et al. 2017), a port of nwojke/deep_sort's Tracker: 8-D Kalman filter per track,
// a matching cascade by time since update on gated cosine appearance distance, then IoU matching
// of unconfirmed and just-missed tracks; tracks are confirmed after n_init hits.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tracker/core/tracker.h"
#include "tracker/deepsort/deepsort_config.h"
#include "tracker/kalman/xyah_kalman.h"
#include "tracker/reid/embedder.h"

namespace ldt::tracker {

class DeepSortTracker : public Tracker {
 public:
  /// `embedder` computes appearance vectors for detections that carry none (may be null when
  /// every detection brings its own embedding). Validates `config`.
  DeepSortTracker(const DeepSortConfig& config, std::unique_ptr<Embedder> embedder);
  /// deep_sort_app's per-frame step: predict, match, update, report confirmed tracks.
  std::vector<Track> Update(const FrameInput& frame) override;
  std::string Name() const override { return "deepsort"; }
  void Reset() override;

 private:
  enum class TrackState { kTentative, kConfirmed, kDeleted };
  struct KalmanTrack {
    XyahGaussian gaussian{XyahMean::Zero(), XyahCovariance::Zero()};
    int id = 0;
    int hits = 1;
    int age = 1;
    int time_since_update = 0;
    TrackState state = TrackState::kTentative;
    double score = 0.0;
    std::vector<std::vector<float>> new_features;  // since the last gallery update
  };
  struct Candidate {  // one detection as the matcher sees it
    Box box;
    XyahMeasurement xyah;
    std::vector<float> feature;  // L2-normalised (all zero if the embedding was zero)
    double score;
  };
  using Matches = std::vector<std::pair<int, int>>;  // (track index, candidate index)

  // min_cost_matching of deep_sort/linear_assignment.py on a (tracks x candidates) cost
  void MinCostMatching(const std::vector<double>& cost, double max_distance,
                       const std::vector<int>& track_indices, std::vector<int>* detection_indices,
                       Matches* matches, std::vector<int>* unmatched_tracks) const;
  std::vector<double> GatedAppearanceCost(const std::vector<Candidate>& dets,
                                          const std::vector<int>& track_indices,
                                          const std::vector<int>& detection_indices) const;
  std::vector<double> IoUCost(const std::vector<Candidate>& dets,
                              const std::vector<int>& track_indices,
                              const std::vector<int>& detection_indices) const;
  std::vector<Candidate> MakeCandidates(const FrameInput& frame);

  DeepSortConfig config_;
  std::unique_ptr<Embedder> embedder_;
  XyahKalmanFilter filter_;
  std::vector<KalmanTrack> tracks_;
  // track id -> gallery (embedding dim x n features, oldest first, n <= gallery_budget)
  std::map<int, Eigen::MatrixXf> gallery_;
  int next_id_ = 1;
};

}  // namespace ldt::tracker
