#include "tracker/ldtrack/track_manager.h"

#include <algorithm>
#include <numeric>

#include "common/error.h"
#include "tracker/core/greedy_nms.h"

namespace ldt::tracker::ldtrack {

TrackManager::TrackManager(const TrackManagementConfig& config) : config_(config) {}

Box ReferenceBox(const TrackQuery& query, double motion_prior) {
  const double frames = motion_prior * (1 + query.inactive_frames);
  Box b = query.box;
  b.left += frames * query.vx;
  b.top += frames * query.vy;
  return b;
}

void TrackManager::Reset() {
  tracks_.clear();
  scores_.clear();
  next_id_ = 1;
}

namespace {

// 1. classification threshold on the track queries (deactivation / reactivation), then
// 2. NMS among the surviving tracks at sigma_iou (higher score wins; ties: older track).
// Returns which tracks continue (active this frame).
std::vector<bool> SurvivingTracks(const std::vector<QueryOutput>& outputs,
                                  const std::vector<TrackQuery>& tracks,
                                  const TrackManagementConfig& config) {
  const size_t n = tracks.size();
  std::vector<bool> candidate(n, false);
  for (size_t i = 0; i < n; ++i) {
    candidate[i] = tracks[i].active ? outputs[i].score >= config.sigma_cls
                                    : outputs[i].score > config.sigma_cls;
  }
  std::vector<size_t> rows;  // the candidates, then their boxes and scores for the NMS
  std::vector<Box> boxes;
  std::vector<double> scores;
  for (size_t i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    rows.push_back(i);
    boxes.push_back(outputs[i].box);
    scores.push_back(outputs[i].score);
    candidate[i] = false;
  }
  for (size_t k : GreedyNms(boxes, scores, config.sigma_iou)) candidate[rows[k]] = true;
  return candidate;
}

// 4. new tracks from the box queries, suppressed by active tracks and by each other; appended to
// *next (whose first `existing` entries are the continuing tracks) with their scores
void BirthTracks(const std::vector<QueryOutput>& boxes, const TrackManagementConfig& config,
                 int* next_id, std::vector<TrackQuery>* next, std::vector<double>* next_scores) {
  std::vector<size_t> fresh;
  std::vector<Box> fresh_boxes;
  std::vector<double> fresh_scores;
  const double birth_threshold = std::max(config.sigma_cls, config.sigma_birth);
  for (size_t j = 0; j < boxes.size(); ++j) {
    if (!(boxes[j].score > birth_threshold)) continue;
    fresh.push_back(j);
    fresh_boxes.push_back(boxes[j].box);
    fresh_scores.push_back(boxes[j].score);
  }
  std::vector<Box> active;  // the continuing tracks hold their place
  for (const TrackQuery& t : *next) {
    if (t.active) active.push_back(t.box);
  }
  for (size_t k : GreedyNms(fresh_boxes, fresh_scores, config.sigma_iou, active)) {
    const QueryOutput& out = boxes[fresh[k]];
    TrackQuery t;
    t.id = (*next_id)++;
    t.box = out.box;
    t.embedding = out.embedding;
    t.active_frames = 1;
    t.confirmed = config.birth_frames <= 1;
    next->push_back(std::move(t));
    next_scores->push_back(out.score);
  }
}

}  // namespace

std::vector<ManagedTrack> TrackManager::Step(const FrameOutputs& outputs) {
  LDT_CHECK(outputs.tracks.size() == tracks_.size(), "got " << outputs.tracks.size()
                                                            << " track outputs for "
                                                            << tracks_.size() << " tracks");
  const std::vector<bool> candidate = SurvivingTracks(outputs.tracks, tracks_, config_);

  // 3. update active tracks; age and remove inactive ones
  std::vector<TrackQuery> next;
  std::vector<double> next_scores;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    TrackQuery t = tracks_[i];
    if (candidate[i]) {
      const Box& now = outputs.tracks[i].box;
      const double frames = 1 + t.inactive_frames;  // since the last box
      t.vx = 0.5 * t.vx + 0.5 * (now.CenterX() - t.box.CenterX()) / frames;
      t.vy = 0.5 * t.vy + 0.5 * (now.CenterY() - t.box.CenterY()) / frames;
      t.active = true;
      t.inactive_frames = 0;
      t.box = now;
      t.embedding = outputs.tracks[i].embedding;
      if (!t.confirmed && ++t.active_frames >= config_.birth_frames) t.confirmed = true;
    } else {
      if (!t.confirmed) continue;  // 5. a tentative track lost before confirmation
      t.active = false;
      t.inactive_frames += 1;
      if (t.inactive_frames > config_.n_reid) continue;
    }
    next.push_back(std::move(t));
    next_scores.push_back(outputs.tracks[i].score);
  }
  BirthTracks(outputs.boxes, config_, &next_id_, &next, &next_scores);
  tracks_ = std::move(next);
  scores_ = std::move(next_scores);

  std::vector<ManagedTrack> active;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (tracks_[i].active && tracks_[i].confirmed)
      active.push_back({tracks_[i].id, tracks_[i].box, scores_[i]});
  }
  return active;
}

}  // namespace ldt::tracker::ldtrack
