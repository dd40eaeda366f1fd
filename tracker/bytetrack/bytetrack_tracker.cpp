#include "tracker/bytetrack/bytetrack_tracker.h"

#include <algorithm>
#include <set>

#include "common/error.h"
#include "tracker/core/hungarian.h"

namespace ldt::tracker {

void ByteTrackConfig::Validate() const {
  auto unit = [](const char* field, double v) {
    if (!(v >= 0.0 && v <= 1.0))
      throw InputError(std::string("bytetrack.") + field + " must be in [0, 1], got " +
                       std::to_string(v));
  };
  unit("track_thresh", track_thresh);
  unit("low_thresh", low_thresh);
  unit("match_thresh", match_thresh);
  unit("second_match_thresh", second_match_thresh);
  unit("unconfirmed_match_thresh", unconfirmed_match_thresh);
  unit("duplicate_iou_distance", duplicate_iou_distance);
  if (!(low_thresh < track_thresh))
    throw InputError("bytetrack.low_thresh must be below bytetrack.track_thresh");
  if (!(new_track_margin >= 0.0))
    throw InputError("bytetrack.new_track_margin must be >= 0, got " + std::to_string(new_track_margin));
  if (track_buffer < 0)
    throw InputError("bytetrack.track_buffer must be >= 0, got " + std::to_string(track_buffer));
  if (!(frame_rate > 0.0))
    throw InputError("bytetrack.frame_rate must be > 0, got " + std::to_string(frame_rate));
  if (!(min_box_area >= 0.0))
    throw InputError("bytetrack.min_box_area must be >= 0, got " + std::to_string(min_box_area));
  if (!(max_aspect_ratio > 0.0))
    throw InputError("bytetrack.max_aspect_ratio must be > 0, got " + std::to_string(max_aspect_ratio));
}

ByteTracker::ByteTracker(const ByteTrackConfig& config) : config_(config) { config_.Validate(); }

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

std::vector<Track> ByteTracker::Update(const FrameInput& frame) {
  ++frame_id_;
  std::vector<std::pair<int, int>> matches;
  std::vector<int> u_track, u_det;

  // split detections by score
  std::vector<STrack> high, low;
  for (const Detection& d : frame.detections) {
    STrack s;
    s.box = d.box;
    s.score = d.score;
    if (d.score > config_.track_thresh) high.push_back(s);
    else if (d.score > config_.low_thresh && d.score < config_.track_thresh) low.push_back(s);
  }

  // Step 1: tracks to match: activated tracked + lost ones; unconfirmed are kept apart
  std::vector<STrack> all;  // stable storage for this frame: tracked first, then lost
  all.reserve(tracked_.size() + lost_.size() + high.size());
  for (STrack& t : tracked_) all.push_back(t);
  for (STrack& t : lost_) all.push_back(t);
  const int n_tracked = static_cast<int>(tracked_.size());
  std::vector<STrack*> unconfirmed, pool;
  for (int k = 0; k < n_tracked; ++k) (all[k].is_activated ? pool : unconfirmed).push_back(&all[k]);
  {
    std::set<int> pool_ids;
    for (STrack* t : pool) pool_ids.insert(t->id);
    for (size_t k = n_tracked; k < all.size(); ++k)
      if (!pool_ids.count(all[k].id)) pool.push_back(&all[k]);
  }
  // predict the pool (lost tracks get zero height velocity first)
  for (STrack* t : pool) {
    if (t->state != TrackState::kTracked) t->gaussian.mean(7) = 0.0;
    t->gaussian = filter_.Predict(t->gaussian);
  }

  std::vector<STrack*> activated, refound, newly_lost, removed;

  // Step 2: first association with high-score detections
  LinearAssignment(IoUDistance(pool, high, config_.fuse_score), static_cast<int>(pool.size()),
                   static_cast<int>(high.size()), config_.match_thresh, &matches, &u_track, &u_det);
  for (const auto& [it, id] : matches) {
    STrack* t = pool[it];
    if (t->state == TrackState::kTracked) {
      UpdateTrack(t, high[id]);
      activated.push_back(t);
    } else {
      ReActivate(t, high[id]);
      refound.push_back(t);
    }
  }

  // Step 3: second association of the remaining tracked tracks with low-score detections
  std::vector<STrack*> remaining;
  for (int it : u_track)
    if (pool[it]->state == TrackState::kTracked) remaining.push_back(pool[it]);
  std::vector<int> u_remaining, u_low;
  LinearAssignment(IoUDistance(remaining, low, false), static_cast<int>(remaining.size()),
                   static_cast<int>(low.size()), config_.second_match_thresh, &matches,
                   &u_remaining, &u_low);
  for (const auto& [it, id] : matches) {
    STrack* t = remaining[it];
    if (t->state == TrackState::kTracked) {
      UpdateTrack(t, low[id]);
      activated.push_back(t);
    } else {
      ReActivate(t, low[id]);
      refound.push_back(t);
    }
  }
  for (int it : u_remaining) {
    STrack* t = remaining[it];
    if (t->state != TrackState::kLost) {
      t->state = TrackState::kLost;
      newly_lost.push_back(t);
    }
  }

  // unconfirmed tracks (one frame old) against the leftover high-score detections
  std::vector<STrack> left;
  for (int id : u_det) left.push_back(high[id]);
  std::vector<int> u_unconfirmed, u_left;
  LinearAssignment(IoUDistance(unconfirmed, left, config_.fuse_score),
                   static_cast<int>(unconfirmed.size()), static_cast<int>(left.size()),
                   config_.unconfirmed_match_thresh, &matches, &u_unconfirmed, &u_left);
  for (const auto& [it, id] : matches) {
    UpdateTrack(unconfirmed[it], left[id]);
    activated.push_back(unconfirmed[it]);
  }
  for (int it : u_unconfirmed) {
    unconfirmed[it]->state = TrackState::kRemoved;
    removed.push_back(unconfirmed[it]);
  }

  // Step 4: new tracks from confident leftovers
  std::vector<STrack> fresh;
  fresh.reserve(u_left.size());
  for (int id : u_left) {
    if (left[id].score < config_.track_thresh + config_.new_track_margin) continue;
    fresh.push_back(left[id]);
    Activate(&fresh.back());
    activated.push_back(&fresh.back());  // reserved above: the pointer stays valid
  }

  // Step 5: state bookkeeping (lost tracks past the buffer are removed)
  const int max_time_lost = static_cast<int>(config_.frame_rate / 30.0 * config_.track_buffer);
  for (size_t k = n_tracked; k < all.size(); ++k) {
    STrack& t = all[k];
    if (frame_id_ - t.frame_id > max_time_lost) {
      t.state = TrackState::kRemoved;
      removed.push_back(&t);
    }
  }

  // tracked = old tracked still tracked, then activated, then refound (joined by id)
  std::vector<STrack> new_tracked;
  std::set<int> tracked_ids;
  auto join = [&](const STrack& t) {
    if (tracked_ids.insert(t.id).second) new_tracked.push_back(t);
  };
  for (int k = 0; k < n_tracked; ++k)
    if (all[k].state == TrackState::kTracked) join(all[k]);
  for (STrack* t : activated) join(*t);
  for (STrack* t : refound) join(*t);
  // lost = old lost not tracked again, plus newly lost, minus the tracks removed in earlier
  // frames; this frame's removed join that list only afterwards (the official order), so a track
  // removed now stays in the lost list, as removed, for one more frame
  std::vector<STrack> new_lost;
  std::set<int> lost_ids;
  for (size_t k = n_tracked; k < all.size(); ++k)
    if (!tracked_ids.count(all[k].id) && !removed_ids_.count(all[k].id) &&
        lost_ids.insert(all[k].id).second)
      new_lost.push_back(all[k]);
  for (STrack* t : newly_lost)
    if (!tracked_ids.count(t->id) && !removed_ids_.count(t->id) && lost_ids.insert(t->id).second)
      new_lost.push_back(*t);
  for (STrack* t : removed) removed_ids_.insert(t->id);

  // remove duplicates between tracked and lost: the younger of a close pair goes
  {
    std::set<size_t> dup_tracked, dup_lost;
    for (size_t p = 0; p < new_tracked.size(); ++p)
      for (size_t q = 0; q < new_lost.size(); ++q) {
        if (1.0 - PairIoU(TrackBox(new_tracked[p]), TrackBox(new_lost[q])) >=
            config_.duplicate_iou_distance)
          continue;
        const int time_p = new_tracked[p].frame_id - new_tracked[p].start_frame;
        const int time_q = new_lost[q].frame_id - new_lost[q].start_frame;
        if (time_p > time_q) dup_lost.insert(q);
        else dup_tracked.insert(p);
      }
    std::vector<STrack> a, b;
    for (size_t p = 0; p < new_tracked.size(); ++p)
      if (!dup_tracked.count(p)) a.push_back(new_tracked[p]);
    for (size_t q = 0; q < new_lost.size(); ++q)
      if (!dup_lost.count(q)) b.push_back(new_lost[q]);
    tracked_ = std::move(a);
    lost_ = std::move(b);
  }

  // report activated tracked tracks (official MOT17 evaluation filters tiny and wide boxes)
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
