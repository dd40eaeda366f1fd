#pragma once
// DeepSORT (Wojke et al. 2017), a port of nwojke/deep_sort's Tracker: 8-D Kalman filter per track,
// a matching cascade by time since update on gated cosine appearance distance, then IoU matching
// of unconfirmed and just-missed tracks; tracks are confirmed after n_init hits.
//
// Follows nwojke/deep_sort (master, f08cf1d): deep_sort/tracker.py (Tracker.predict, update,
// _match, _initiate_track), track.py (Track.predict, update, mark_missed), linear_assignment.py
// (min_cost_matching, matching_cascade, gate_cost_matrix), nn_matching.py
// (NearestNeighborDistanceMetric "cosine": partial_fit, distance, _nn_cosine_distance),
// iou_matching.py (iou_cost), kalman_filter.py (tracker/kalman/xyah_kalman.*, chi_square.h),
// and deep_sort_app.py's per-frame steps (create_detections' min_detection_height, min_confidence,
// application_util/preprocessing.py non_max_suppression, the output rule).
// Where the reference differs from the paper, the reference is followed: the association cost is
// the cosine distance alone with the Mahalanobis distance only as a gate (the paper's lambda = 0);
// a confirmed track can be re-found by the cascade up to max_age - 1 missed frames (it is deleted
// when time_since_update > max_age, and the cascade covers 1..max_age after predict); tentative
// tracks' features reach the gallery only once they are confirmed.
//
// Departures from nwojke/deep_sort (each: what, why):
//  - Detections without an embedding get one from a pluggable Embedder (ReidNet or colour
//    histogram) instead of the reference's precomputed MARS CNN features: this project's
//    detectors have no such file. Detections that bring an embedding use it unchanged.
//  - Features are L2-normalised once per detection and the gallery stores them normalised; the
//    reference stores raw features and normalises both sides in _cosine_distance. Same distance
//    up to float rounding. An all-zero feature gets distance 1 to everything (the reference gives
//    NaN and scipy then raises).
//  - gallery_budget (nn_budget) must be >= 1: deep_sort_app's default nn_budget=None (unbounded)
//    has no equivalent; the default 100 is the reference README's MOT16 command line. Likewise
//    min_detection_score defaults to that command line's --min_confidence=0.3 (the app's own
//    default is 0.8; evaluate_motchallenge.py uses 0.3).
//  - Boxes with height <= 0 are dropped whatever min_detection_height is (the reference divides
//    by the height in to_xyah).
//  - IoU uses tracker/core's TrackEval conventions: zero-area boxes give IoU 0 where the
//    reference's iou() would give NaN. Identical for boxes with positive area.
//  - Track::score (the last associated detection's confidence) is reported; the reference
//    writes no score. max_output_time_since_update (default 1 = the app's rule
//    `is_confirmed() and time_since_update <= 1`) and gate_only_position (default false =
//    gate_cost_matrix's only_position) are options whose defaults are the reference.
//  - Order of equal-cost ties only: the IoU stage's rows are unconfirmed tracks then the
//    just-missed confirmed ones in track order, where the reference takes the latter from a Python
//    set (CPython's hash order: ascending only while the indices fit the set's table); NMS sorts
//    by score stably (equal scores: the later detection first) where np.argsort's default kind
//    promises no order among equal scores. Either can only change which of equal-cost pairs is
//    chosen or which of the tracks born in one frame gets which id.
//  - SolveAssignment is a port of scipy's linear_sum_assignment (same tie-breaking), not scipy.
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
  void Associate(const std::vector<Candidate>& dets, std::vector<int>* free_dets, Matches* matches,
                 std::vector<int>* unmatched_tracks) const;
  void ApplyMatches(const std::vector<Candidate>& dets, const Matches& matches,
                    const std::vector<int>& unmatched_tracks, const std::vector<int>& free_dets);
  void UpdateGallery();

  DeepSortConfig config_;
  std::unique_ptr<Embedder> embedder_;
  XyahKalmanFilter filter_;
  std::vector<KalmanTrack> tracks_;
  // track id -> gallery (embedding dim x n features, oldest first, n <= gallery_budget)
  std::map<int, Eigen::MatrixXf> gallery_;
  int next_id_ = 1;
};

}  // namespace ldt::tracker
