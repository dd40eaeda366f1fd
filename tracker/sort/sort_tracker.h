#pragma once
// SORT (Bewley et al. 2016): a constant-velocity Kalman filter per track and Hungarian assignment
// on IoU, a line-by-line port of sort.py's Sort.update (same association and output rule).
#include <string>
#include <vector>

#include "tracker/core/hungarian.h"
#include "tracker/core/tracker.h"
#include "tracker/kalman/sort_kalman.h"
#include "tracker/sort/sort_config.h"

namespace ldt::tracker {

class SortTracker : public Tracker {
 public:
  /// Validates `config` (ldt::InputError on a bad value).
  explicit SortTracker(const SortConfig& config);
  /// sort.py's update: predict, associate, update, create, report and prune. The image is unused.
  std::vector<Track> Update(const FrameInput& frame) override;
  std::string Name() const override { return "sort"; }
  void Reset() override;

 private:
  struct BoxTrack {  // sort.py's KalmanBoxTracker
    SortKalmanFilter filter;
    int id = 0;
    int time_since_update = 0;
    int hits = 0;
    int hit_streak = 0;
    int age = 0;
    double score = 0.0;
  };
  std::vector<Box> PredictTracks();
  std::vector<int> AssociateAndUpdate(const std::vector<const Detection*>& dets,
                                      const std::vector<Box>& predicted);
  Assignment MatchOnIoU(const std::vector<double>& iou, int nd, int nt) const;
  std::vector<Track> ReportAndPrune();

  SortConfig config_;
  std::vector<BoxTrack> tracks_;
  int frame_count_ = 0;
  int next_id_ = 1;
};

}  // namespace ldt::tracker
