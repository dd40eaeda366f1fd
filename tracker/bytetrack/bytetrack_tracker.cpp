#include "tracker/bytetrack/bytetrack_tracker.h"

#include <algorithm>
#include <set>

#include "common/error.h"
#include "tracker/core/hungarian.h"

namespace ldt::tracker {

void ByteTrackConfig::Validate() const {
  ValidateFields(*this, "bytetrack");
  if (!(low_thresh < track_thresh)) {
    throw InputError("bytetrack.low_thresh: must be below bytetrack.track_thresh, got " +
                     FieldValueText(low_thresh) + " and " + FieldValueText(track_thresh));
  }
}

ByteTracker::ByteTracker(const ByteTrackConfig& config) : config_(config) {
  config_.Validate();
}

void ByteTracker::Reset() {
  tracked_.clear();
  lost_.clear();
  removed_ids_.clear();
  frame_id_ = 0;
  next_id_ = 1;
}

Box ByteTracker::TrackBox(const STrack& t) const {
  return t.has_filter ? XyahToBox(t.gaussian.mean) : t.box;
}

void ByteTracker::Activate(STrack* t) {
  t->id = next_id_++;
  t->gaussian = filter_.Initiate(BoxToXyah(t->box));
  t->has_filter = true;
  t->tracklet_len = 0;
  t->state = TrackState::kTracked;
  if (frame_id_ == 1) t->is_activated = true;
  t->frame_id = frame_id_;
  t->start_frame = frame_id_;
}

void ByteTracker::UpdateTrack(STrack* t, const STrack& det) {
  t->frame_id = frame_id_;
  ++t->tracklet_len;
  t->gaussian = filter_.Update(t->gaussian, BoxToXyah(det.box));
  t->state = TrackState::kTracked;
  t->is_activated = true;
  t->score = det.score;
}

void ByteTracker::ReActivate(STrack* t, const STrack& det) {
  t->gaussian = filter_.Update(t->gaussian, BoxToXyah(det.box));
  t->tracklet_len = 0;
  t->state = TrackState::kTracked;
  t->is_activated = true;
  t->frame_id = frame_id_;
  t->score = det.score;
}

void ByteTracker::LinearAssignment(const std::vector<double>& cost, int rows, int cols,
                                   double thresh, std::vector<std::pair<int, int>>* matches,
                                   std::vector<int>* unmatched_rows,
                                   std::vector<int>* unmatched_cols) {
  matches->clear();
  unmatched_rows->clear();
  unmatched_cols->clear();
  std::vector<char> row_used(rows, 0), col_used(cols, 0);
  if (rows > 0 && cols > 0) {
    // extended (rows + cols) square matrix: leaving a row or a column free costs thresh / 2
    const int n = rows + cols;
    std::vector<double> ext(static_cast<size_t>(n) * n, thresh / 2.0);
    for (int i = rows; i < n; ++i)
      for (int j = cols; j < n; ++j) ext[static_cast<size_t>(i) * n + j] = 0.0;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        ext[static_cast<size_t>(i) * n + j] = cost[static_cast<size_t>(i) * cols + j];
    for (const auto& [r, c] : SolveAssignment(ext, n, n)) {
      if (r < rows && c < cols) {
        matches->emplace_back(r, c);
        row_used[r] = col_used[c] = 1;
      }
    }
  }
  for (int r = 0; r < rows; ++r)
    if (!row_used[r]) unmatched_rows->push_back(r);
  for (int c = 0; c < cols; ++c)
    if (!col_used[c]) unmatched_cols->push_back(c);
}

double PixelInclusiveIoU(const Box& a, const Box& b) {
  // cython_bbox.bbox_overlaps on (x1, y1, x2, y2), in its order of operations
  const double ax2 = a.left + a.width, ay2 = a.top + a.height;
  const double bx2 = b.left + b.width, by2 = b.top + b.height;
  const double iw = std::min(ax2, bx2) - std::max(a.left, b.left) + 1.0;
  if (!(iw > 0.0)) return 0.0;
  const double ih = std::min(ay2, by2) - std::max(a.top, b.top) + 1.0;
  if (!(ih > 0.0)) return 0.0;
  const double b_area = (bx2 - b.left + 1.0) * (by2 - b.top + 1.0);
  const double union_area = (ax2 - a.left + 1.0) * (ay2 - a.top + 1.0) + b_area - iw * ih;
  return iw * ih / union_area;
}

double ByteTracker::PairIoU(const Box& a, const Box& b) const {
  return config_.pixel_inclusive_iou ? PixelInclusiveIoU(a, b) : IoU(a, b);
}

std::vector<double> ByteTracker::IoUDistance(const std::vector<STrack*>& tracks,
                                             const std::vector<STrack>& dets, bool fuse) const {
  std::vector<double> cost(tracks.size() * dets.size());
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Box a = TrackBox(*tracks[i]);
    for (size_t j = 0; j < dets.size(); ++j) {
      // matching.iou_distance, then fuse_score: 1 - (1 - cost) * score, in numpy's order
      const double distance = 1.0 - PairIoU(a, dets[j].box);
      cost[i * dets.size() + j] = fuse ? 1.0 - (1.0 - distance) * dets[j].score : distance;
    }
  }
  return cost;
}

// One frame of BYTE, in the steps of the official BYTETracker.update (each helper below is one).
std::vector<Track> ByteTracker::Update(const FrameInput& frame) {
  ++frame_id_;
  std::vector<STrack> high, low;
  SplitByScore(frame.detections, &high, &low);
  FrameWork w;
  CollectPool(&w, high.size());
  const std::vector<int> u_det = AssociateTracked(high, low, &w);
  std::vector<STrack> left;
  for (int id : u_det) left.push_back(high[id]);
  AssociateUnconfirmed(left, &w);
  ExpireLost(&w);
  MergeLists(w);
  return Report();
}

void ByteTracker::SplitByScore(const std::vector<Detection>& detections, std::vector<STrack>* high,
                               std::vector<STrack>* low) const {
  for (const Detection& d : detections) {
    STrack s;
    s.box = d.box;
    s.score = d.score;
    if (d.score > config_.track_thresh)
      high->push_back(s);
    else if (d.score > config_.low_thresh && d.score < config_.track_thresh)
      low->push_back(s);
  }
}

// Step 1: tracks to match: activated tracked + lost ones; unconfirmed are kept apart. `all` is
// this frame's stable storage (tracked first, then lost), reserved so the pointers stay valid.
void ByteTracker::CollectPool(FrameWork* w, size_t num_high) {
  w->all.reserve(tracked_.size() + lost_.size() + num_high);
  for (STrack& t : tracked_) w->all.push_back(t);
  for (STrack& t : lost_) w->all.push_back(t);
  w->n_tracked = static_cast<int>(tracked_.size());
  for (int k = 0; k < w->n_tracked; ++k)
    (w->all[k].is_activated ? w->pool : w->unconfirmed).push_back(&w->all[k]);
  std::set<int> pool_ids;
  for (STrack* t : w->pool) pool_ids.insert(t->id);
  for (size_t k = w->n_tracked; k < w->all.size(); ++k)
    if (!pool_ids.count(w->all[k].id)) w->pool.push_back(&w->all[k]);
  // predict the pool (lost tracks get zero height velocity first)
  for (STrack* t : w->pool) {
    if (t->state != TrackState::kTracked) t->gaussian.mean(7) = 0.0;
    t->gaussian = filter_.Predict(t->gaussian);
  }
}

void ByteTracker::ApplyMatches(const std::vector<std::pair<int, int>>& matches,
                               const std::vector<STrack*>& tracks, const std::vector<STrack>& dets,
                               FrameWork* w) {
  for (const auto& [it, id] : matches) {
    STrack* t = tracks[it];
    if (t->state == TrackState::kTracked) {
      UpdateTrack(t, dets[id]);
      w->activated.push_back(t);
    } else {
      ReActivate(t, dets[id]);
      w->refound.push_back(t);
    }
  }
}

// Steps 2 and 3: the pool against the high-score detections, then the pool's remaining tracked
// tracks against the low-score ones (those still unmatched are lost). Returns the indices of the
// unmatched high-score detections.
std::vector<int> ByteTracker::AssociateTracked(const std::vector<STrack>& high,
                                               const std::vector<STrack>& low, FrameWork* w) {
  std::vector<std::pair<int, int>> matches;
  std::vector<int> u_track, u_det;
  LinearAssignment(IoUDistance(w->pool, high, config_.fuse_score), static_cast<int>(w->pool.size()),
                   static_cast<int>(high.size()), config_.match_thresh, &matches, &u_track, &u_det);
  ApplyMatches(matches, w->pool, high, w);

  std::vector<STrack*> remaining;
  for (int it : u_track)
    if (w->pool[it]->state == TrackState::kTracked) remaining.push_back(w->pool[it]);
  std::vector<int> u_remaining, u_low;
  LinearAssignment(IoUDistance(remaining, low, false), static_cast<int>(remaining.size()),
                   static_cast<int>(low.size()), config_.second_match_thresh, &matches,
                   &u_remaining, &u_low);
  ApplyMatches(matches, remaining, low, w);
  for (int it : u_remaining) {
    STrack* t = remaining[it];
    if (t->state != TrackState::kLost) {
      t->state = TrackState::kLost;
      w->newly_lost.push_back(t);
    }
  }
  return u_det;
}

// unconfirmed tracks (one frame old) against the leftover high-score detections; those unmatched
// are removed. Step 4: new tracks from the confident leftovers.
void ByteTracker::AssociateUnconfirmed(const std::vector<STrack>& left, FrameWork* w) {
  std::vector<std::pair<int, int>> matches;
  std::vector<int> u_unconfirmed, u_left;
  LinearAssignment(IoUDistance(w->unconfirmed, left, config_.fuse_score),
                   static_cast<int>(w->unconfirmed.size()), static_cast<int>(left.size()),
                   config_.unconfirmed_match_thresh, &matches, &u_unconfirmed, &u_left);
  for (const auto& [it, id] : matches) {
    UpdateTrack(w->unconfirmed[it], left[id]);
    w->activated.push_back(w->unconfirmed[it]);
  }
  for (int it : u_unconfirmed) {
    w->unconfirmed[it]->state = TrackState::kRemoved;
    w->removed.push_back(w->unconfirmed[it]);
  }
  w->fresh.reserve(u_left.size());
  for (int id : u_left) {
    if (left[id].score < config_.track_thresh + config_.new_track_margin) continue;
    w->fresh.push_back(left[id]);
    Activate(&w->fresh.back());
    w->activated.push_back(&w->fresh.back());  // reserved above: the pointer stays valid
  }
}

// Step 5: lost tracks past the buffer are removed
void ByteTracker::ExpireLost(FrameWork* w) {
  const int max_time_lost = static_cast<int>(config_.frame_rate / 30.0 * config_.track_buffer);
  for (size_t k = w->n_tracked; k < w->all.size(); ++k) {
    STrack& t = w->all[k];
    if (frame_id_ - t.frame_id > max_time_lost) {
      t.state = TrackState::kRemoved;
      w->removed.push_back(&t);
    }
  }
}

// the next frame's tracked and lost lists
void ByteTracker::MergeLists(const FrameWork& w) {
  // tracked = old tracked still tracked, then activated, then refound (joined by id)
  std::vector<STrack> new_tracked;
  std::set<int> tracked_ids;
  auto join = [&](const STrack& t) {
    if (tracked_ids.insert(t.id).second) new_tracked.push_back(t);
  };
  for (int k = 0; k < w.n_tracked; ++k)
    if (w.all[k].state == TrackState::kTracked) join(w.all[k]);
  for (STrack* t : w.activated) join(*t);
  for (STrack* t : w.refound) join(*t);
  // lost = old lost not tracked again, plus newly lost, minus the tracks removed in earlier
  // frames; this frame's removed join that list only afterwards (the official order), so a track
  // removed now stays in the lost list, as removed, for one more frame
  std::vector<STrack> new_lost;
  std::set<int> lost_ids;
  for (size_t k = w.n_tracked; k < w.all.size(); ++k)
    if (!tracked_ids.count(w.all[k].id) && !removed_ids_.count(w.all[k].id) &&
        lost_ids.insert(w.all[k].id).second)
      new_lost.push_back(w.all[k]);
  for (STrack* t : w.newly_lost)
    if (!tracked_ids.count(t->id) && !removed_ids_.count(t->id) && lost_ids.insert(t->id).second)
      new_lost.push_back(*t);
  for (STrack* t : w.removed) removed_ids_.insert(t->id);
  RemoveDuplicates(std::move(new_tracked), std::move(new_lost));
}

// duplicates between tracked and lost: the younger of a close pair goes
void ByteTracker::RemoveDuplicates(std::vector<STrack> tracked, std::vector<STrack> lost) {
  std::set<size_t> dup_tracked, dup_lost;
  for (size_t p = 0; p < tracked.size(); ++p)
    for (size_t q = 0; q < lost.size(); ++q) {
      if (1.0 - PairIoU(TrackBox(tracked[p]), TrackBox(lost[q])) >= config_.duplicate_iou_distance)
        continue;
      const int time_p = tracked[p].frame_id - tracked[p].start_frame;
      const int time_q = lost[q].frame_id - lost[q].start_frame;
      if (time_p > time_q)
        dup_lost.insert(q);
      else
        dup_tracked.insert(p);
    }
  tracked_.clear();
  lost_.clear();
  for (size_t p = 0; p < tracked.size(); ++p)
    if (!dup_tracked.count(p)) tracked_.push_back(tracked[p]);
  for (size_t q = 0; q < lost.size(); ++q)
    if (!dup_lost.count(q)) lost_.push_back(lost[q]);
}

// activated tracked tracks (the official MOT17 evaluation filters tiny and wide boxes)
std::vector<Track> ByteTracker::Report() const {
  std::vector<Track> out;
  for (const STrack& t : tracked_) {
    if (!t.is_activated) continue;
    const Box b = TrackBox(t);
    if (b.Area() <= config_.min_box_area || b.width / b.height > config_.max_aspect_ratio) continue;
    out.push_back(Track{t.id, b, t.score});
  }
  return out;
}

}  // namespace ldt::tracker
