#include "tracker/sort/sort_tracker.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "tracker/core/hungarian.h"

namespace ldt::tracker {

void SortConfig::Validate() const {
  ValidateFields(*this, "sort");
}

SortTracker::SortTracker(const SortConfig& config) : config_(config) {
  config_.Validate();
}

void SortTracker::Reset() {
  tracks_.clear();
  frame_count_ = 0;
  next_id_ = 1;
}

// One frame of sort.py's Sort.update, in its steps.
std::vector<Track> SortTracker::Update(const FrameInput& frame) {
  ++frame_count_;
  std::vector<const Detection*> dets;
  for (const Detection& d : frame.detections)
    if (d.score >= config_.min_detection_score) dets.push_back(&d);
  const std::vector<Box> predicted = PredictTracks();
  // a new track per unmatched detection, in sort.py's order
  for (int i : AssociateAndUpdate(dets, predicted)) {
    BoxTrack t{SortKalmanFilter(dets[i]->box)};
    t.id = next_id_++;
    t.score = dets[i]->score;
    tracks_.push_back(std::move(t));
  }
  return ReportAndPrune();
}

// predicts every track and drops those whose prediction is not a number; returns the predicted
// boxes in track order
std::vector<Box> SortTracker::PredictTracks() {
  std::vector<Box> predicted;
  std::vector<BoxTrack> kept;
  for (BoxTrack& t : tracks_) {
    t.filter.Predict();
    ++t.age;
    if (t.time_since_update > 0) t.hit_streak = 0;
    ++t.time_since_update;
    const Box b = t.filter.box();
    if (std::isnan(b.left) || std::isnan(b.top) || std::isnan(b.width) || std::isnan(b.height))
      continue;
    predicted.push_back(b);
    kept.push_back(std::move(t));
  }
  tracks_ = std::move(kept);
  return predicted;
}

// sort.py's associate_detections_to_trackers on IoU (detections rows, tracks columns) and the
// update of the matched tracks. Returns the unmatched detections in sort.py's order of new
// tracks: first those no pair touched (index order), then those whose assigned pair fell below
// the threshold (in match order); ids follow this order.
std::vector<int> SortTracker::AssociateAndUpdate(const std::vector<const Detection*>& dets,
                                                 const std::vector<Box>& predicted) {
  const int nd = static_cast<int>(dets.size()), nt = static_cast<int>(tracks_.size());
  std::vector<int> unmatched_dets;
  if (nd == 0 || nt == 0) {
    for (int i = 0; i < nd; ++i) unmatched_dets.push_back(i);
    return unmatched_dets;
  }
  std::vector<double> iou(static_cast<size_t>(nd) * nt);
  for (int i = 0; i < nd; ++i)
    for (int j = 0; j < nt; ++j) iou[i * nt + j] = IoU(dets[i]->box, predicted[j]);
  const Assignment pairs = MatchOnIoU(iou, nd, nt);
  std::vector<char> in_pair(nd, 0);
  for (const auto& [i, j] : pairs) in_pair[i] = 1;
  for (int i = 0; i < nd; ++i)
    if (!in_pair[i]) unmatched_dets.push_back(i);
  for (const auto& [i, j] : pairs) {
    if (iou[i * nt + j] < config_.iou_threshold) {
      unmatched_dets.push_back(i);
      continue;
    }
    BoxTrack& t = tracks_[j];
    t.time_since_update = 0;
    ++t.hits;
    ++t.hit_streak;
    t.score = dets[i]->score;
    t.filter.Update(dets[i]->box);
  }
  return unmatched_dets;
}

// the assignment on the nd x nt IoU matrix; sort.py's shortcut: a one-to-one above-threshold
// pattern is taken as is
Assignment SortTracker::MatchOnIoU(const std::vector<double>& iou, int nd, int nt) const {
  std::vector<int> row_count(nd, 0), col_count(nt, 0);
  for (int i = 0; i < nd; ++i)
    for (int j = 0; j < nt; ++j)
      if (iou[i * nt + j] > config_.iou_threshold) ++row_count[i], ++col_count[j];
  Assignment pairs;
  if (*std::max_element(row_count.begin(), row_count.end()) == 1 &&
      *std::max_element(col_count.begin(), col_count.end()) == 1) {
    for (int i = 0; i < nd; ++i)
      for (int j = 0; j < nt; ++j)
        if (iou[i * nt + j] > config_.iou_threshold) pairs.emplace_back(i, j);
    return pairs;
  }
  std::vector<double> cost(iou.size());
  for (size_t k = 0; k < iou.size(); ++k) cost[k] = -iou[k];
  return SolveAssignment(cost, nd, nt);
}

// the confirmed, just-updated tracks (in sort.py's reversed order); tracks unseen for more than
// max_age frames are removed
std::vector<Track> SortTracker::ReportAndPrune() {
  std::vector<Track> out;
  for (int k = static_cast<int>(tracks_.size()) - 1; k >= 0; --k) {
    const BoxTrack& t = tracks_[k];
    if (t.time_since_update < 1 &&
        (t.hit_streak >= config_.min_hits || frame_count_ <= config_.min_hits))
      out.push_back(Track{t.id, t.filter.box(), t.score});
    if (t.time_since_update > config_.max_age) tracks_.erase(tracks_.begin() + k);
  }
  return out;
}

}  // namespace ldt::tracker
