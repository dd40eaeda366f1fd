#include "tracker/ldtrack/track_manager.h"

#include <algorithm>
#include <numeric>

#include "common/error.h"
#include "tracker/core/greedy_nms.h"
#include "tracker/core/hungarian.h"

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

// `box` grown about its centre to at least `min_px` wide and tall (unchanged when it already is).
Box GrownTo(const Box& box, double min_px) {
  Box b = box;
  if (b.width < min_px) {
    b.left -= 0.5 * (min_px - b.width);
    b.width = min_px;
  }
  if (b.height < min_px) {
    b.top -= 0.5 * (min_px - b.height);
    b.height = min_px;
  }
  return b;
}

// Greedy NMS at sigma_iou among the outputs marked in `marked` (and against `keepers`), on boxes
// grown to at least nms_min_px: the survivors as indices into `outputs`, by descending rank
// (GreedyNms's order). The rank of output i is `ranks[i]` where `ranks` is given, else its score.
std::vector<size_t> MarkedSurvivors(const std::vector<QueryOutput>& outputs,
                                    const std::vector<bool>& marked,
                                    const TrackManagementConfig& config,
                                    const std::vector<Box>& keepers = {},
                                    const std::vector<double>& ranks = {}) {
  std::vector<size_t> rows;
  std::vector<Box> boxes;
  std::vector<double> scores;
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (!marked[i]) continue;
    rows.push_back(i);
    boxes.push_back(GrownTo(outputs[i].box, config.nms_min_px));
    scores.push_back(ranks.empty() ? outputs[i].score : ranks[i]);
  }
  std::vector<Box> grown_keepers;
  for (const Box& k : keepers) grown_keepers.push_back(GrownTo(k, config.nms_min_px));
  std::vector<size_t> survivors;
  for (size_t k : GreedyNms(boxes, scores, config.sigma_iou, grown_keepers))
    survivors.push_back(rows[k]);
  return survivors;
}

// The NMS rank of each track output with continuity_first: the IoU of its new box with the
// track's reference box (the box its query was placed at); empty (rank by score) without it.
std::vector<double> ContinuityRanks(const std::vector<QueryOutput>& outputs,
                                    const std::vector<TrackQuery>& tracks,
                                    const TrackManagementConfig& config) {
  std::vector<double> ranks;
  if (config.continuity_first == 0) return ranks;
  for (size_t i = 0; i < tracks.size(); ++i)
    ranks.push_back(IoU(outputs[i].box, ReferenceBox(tracks[i], config.motion_prior)));
  return ranks;
}

// 1. classification threshold on the track queries (deactivation / reactivation), then
// 2. NMS among the surviving tracks at sigma_iou (higher score wins, or with continuity_first the
// box nearer its reference box; ties: older track; with active_first, the active tracks first,
// then the reactivated ones against those kept). Returns which tracks continue (active this
// frame).
std::vector<bool> SurvivingTracks(const std::vector<QueryOutput>& outputs,
                                  const std::vector<TrackQuery>& tracks,
                                  const TrackManagementConfig& config) {
  const size_t n = tracks.size();
  std::vector<bool> candidate(n, false);
  for (size_t i = 0; i < n; ++i) {
    candidate[i] = tracks[i].active ? outputs[i].score >= config.sigma_cls
                                    : outputs[i].score > config.sigma_cls;
  }
  const std::vector<double> ranks = ContinuityRanks(outputs, tracks, config);
  std::vector<bool> survives(n, false);
  if (config.active_first == 0) {
    for (size_t i : MarkedSurvivors(outputs, candidate, config, {}, ranks)) survives[i] = true;
    return survives;
  }
  std::vector<bool> active(n), reactivated(n);
  for (size_t i = 0; i < n; ++i) {
    active[i] = candidate[i] && tracks[i].active;
    reactivated[i] = candidate[i] && !tracks[i].active;
  }
  std::vector<Box> kept;
  for (size_t i : MarkedSurvivors(outputs, active, config, {}, ranks)) {
    survives[i] = true;
    kept.push_back(outputs[i].box);
  }
  for (size_t i : MarkedSurvivors(outputs, reactivated, config, kept, ranks)) survives[i] = true;
  return survives;
}

// The box queries that could start a track: score above the birth threshold.
std::vector<bool> BirthCandidates(const std::vector<QueryOutput>& boxes,
                                  const TrackManagementConfig& config) {
  const double birth_threshold = std::max(config.sigma_cls, config.sigma_birth);
  std::vector<bool> candidate(boxes.size());
  for (size_t j = 0; j < boxes.size(); ++j) candidate[j] = boxes[j].score > birth_threshold;
  return candidate;
}

// One-to-one matching of tracks to box queries by IoU (Hungarian on 1 - IoU), pairs with IoU >=
// min_iou only: (index into `tracks`, index into `queries`) pairs.
Assignment MatchByIou(const std::vector<Box>& tracks, const std::vector<Box>& queries,
                      double min_iou) {
  if (tracks.empty() || queries.empty()) return {};
  std::vector<double> cost = IoUMatrix(tracks, queries);
  for (double& c : cost) c = 1.0 - c;
  return MatchBelowCost(cost, static_cast<int>(tracks.size()), static_cast<int>(queries.size()),
                        1.0 - min_iou);
}

// Track-box association (adopt_iou, reid_iou): the birth candidates are reduced by NMS among
// themselves; active tracks in *next take the box of their best match (keeping their embedding and
// score), then inactive ones are reactivated on a remaining match (taking its box, embedding and
// score); both matches take the IoU of boxes grown to at least `min_px` (match_min_px in frame
// px). Matched box queries are cleared in *candidate, so they start no track.
void AssociateBoxQueries(const std::vector<QueryOutput>& boxes, const TrackManagementConfig& config,
                         double min_px, std::vector<bool>* candidate, std::vector<TrackQuery>* next,
                         std::vector<double>* next_scores) {
  // indices into boxes, after NMS among the candidates
  std::vector<size_t> free = MarkedSurvivors(boxes, *candidate, config);
  auto match = [&](bool active, double min_iou) {
    if (min_iou <= 0.0) return;
    std::vector<size_t> tracks;
    std::vector<Box> track_boxes, query_boxes;
    for (size_t i = 0; i < next->size(); ++i) {
      const TrackQuery& t = (*next)[i];
      if (t.active != active) continue;
      tracks.push_back(i);
      track_boxes.push_back(GrownTo(t.box, min_px));
    }
    for (size_t j : free) query_boxes.push_back(GrownTo(boxes[j].box, min_px));
    std::vector<bool> used(free.size(), false);
    for (const auto& [r, c] : MatchByIou(track_boxes, query_boxes, min_iou)) {
      TrackQuery& t = (*next)[tracks[r]];
      const QueryOutput& q = boxes[free[c]];
      t.box = q.box;
      if (!active) {
        t.active = true;
        t.inactive_frames = 0;
        t.embedding = q.embedding;
        (*next_scores)[tracks[r]] = q.score;
      }
      used[c] = true;
      (*candidate)[free[c]] = false;
    }
    std::vector<size_t> rest;
    for (size_t c = 0; c < free.size(); ++c) {
      if (!used[c]) rest.push_back(free[c]);
    }
    free = std::move(rest);
  };
  match(true, config.adopt_iou);
  match(false, config.reid_iou);
}

// Whether a tentative track may be reported: active in birth_frames consecutive frames and, when
// born under birth_support_frames, supported in that many.
bool ReadyToConfirm(const TrackQuery& t, const TrackManagementConfig& config) {
  return t.active_frames >= config.birth_frames && t.support_needed == 0;
}

// Whether at least `share` of `box`'s area lies inside one of `others` (a box of no area: false).
bool InsideAny(const Box& box, const std::vector<Box>& others, double share) {
  const double area = box.Area();
  if (!(area > 0.0)) return false;
  return std::any_of(others.begin(), others.end(), [&](const Box& o) {
    const double overlap = IntersectionArea(box, o);
    return overlap > 0.0 && overlap >= share * area;
  });
}

// The boxes of the support pass that count as support: score > sigma_cls (computed once per frame
// for both detection support and birth_support).
std::vector<Box> SupportBoxes(const FrameOutputs& outputs, const TrackManagementConfig& config) {
  std::vector<Box> found;
  for (const QueryOutput& q : outputs.support) {
    if (q.score > config.sigma_cls) found.push_back(q.box);
  }
  return found;
}

// Whether a support box overlaps `box` at IoU >= support_iou.
bool Supported(const Box& box, const std::vector<Box>& support,
               const TrackManagementConfig& config) {
  return std::any_of(support.begin(), support.end(),
                     [&](const Box& b) { return IoU(box, b) >= config.support_iou; });
}

// 4. new tracks from the box queries marked in `candidate`, suppressed by active tracks and by
// each other (and, with birth_ioa, by lying inside an active track's box; with birth_support, such
// a box, or every box when birth_ioa is 0, needs one of `support`, the SupportBoxes, over it, and
// with birth_support_frames N > 1 such a track is tentative until supported in N frames);
// appended to *next (after the continuing tracks) with their scores
void BirthTracks(const std::vector<QueryOutput>& boxes, const std::vector<Box>& support,
                 const std::vector<bool>& candidate, const TrackManagementConfig& config,
                 int* next_id, std::vector<TrackQuery>* next, std::vector<double>* next_scores) {
  std::vector<Box> active;  // the continuing tracks hold their place
  for (const TrackQuery& t : *next) {
    if (t.active) active.push_back(t.box);
  }
  const bool need_support = config.birth_support && config.support_iou > 0.0;
  for (size_t j : MarkedSurvivors(boxes, candidate, config, active)) {
    const QueryOutput& out = boxes[j];
    // stopped by birth_ioa, or (birth_support with birth_ioa 0) any birth, unless supported
    const bool gated =
        config.birth_ioa > 0.0 ? InsideAny(out.box, active, config.birth_ioa) : need_support;
    if (gated && !(need_support && Supported(out.box, support, config))) continue;
    TrackQuery t;
    t.id = (*next_id)++;
    t.box = out.box;
    t.embedding = out.embedding;
    t.active_frames = 1;
    t.support_needed = gated ? config.birth_support_frames - 1 : 0;  // its birth frame counts
    t.confirmed = config.birth_frames <= 1 && t.support_needed == 0;
    next->push_back(std::move(t));
    next_scores->push_back(out.score);
  }
}

// 5b. detection support: active tracks in *next that no support box with score > sigma_cls overlaps
// at IoU >= support_iou count one more unsupported frame, the others restart at 0. Those
// unsupported for support_frames frames become inactive, as if since the frame the limit was
// reached (so a track whose own query keeps reactivating it still ages out after n_reid frames);
// with support_hold, as if inactive for this frame only (so it ages only in the frames its own
// query misses, and is reported again once supported). With support_score, a track whose own
// score this frame is above it counts as supported too. `found` are the frame's SupportBoxes. In a
// frame whose support pass was `skipped` (support_every > 1) no track is checked: each keeps its
// count, and one at the limit stays inactive; a failed check counts support_every frames. A
// tentative track waiting for support (birth_support_frames) counts its supported frames down and
// is confirmed at 0.
void ApplyDetectionSupport(const std::vector<Box>& found, bool skipped,
                           const TrackManagementConfig& config, std::vector<TrackQuery>* next,
                           std::vector<double>* next_scores) {
  std::vector<TrackQuery> kept;
  std::vector<double> kept_scores;
  for (size_t i = 0; i < next->size(); ++i) {
    TrackQuery& t = (*next)[i];
    if (t.active) {
      if (!skipped) {
        const bool supported =
            (config.support_score > 0.0 && (*next_scores)[i] > config.support_score) ||
            Supported(t.box, found, config);
        t.unsupported_frames = supported ? 0 : t.unsupported_frames + config.support_every;
        if (supported && t.support_needed > 0) --t.support_needed;
        if (!t.confirmed) t.confirmed = ReadyToConfirm(t, config);
      }
      if (t.unsupported_frames >= config.support_frames) {
        t.active = false;
        t.inactive_frames =
            config.support_hold ? 1 : t.unsupported_frames - config.support_frames + 1;
      }
    }
    if (!t.active && (!t.confirmed || t.inactive_frames > config.n_reid)) continue;
    kept.push_back(std::move(t));
    kept_scores.push_back((*next_scores)[i]);
  }
  *next = std::move(kept);
  *next_scores = std::move(kept_scores);
}

}  // namespace

void TrackManager::CompensateMotion(const ImageMotion& motion, int image_width, int image_height) {
  if (motion.IsIdentity()) return;
  for (TrackQuery& t : tracks_) t.box = motion.Apply(t.box);
  if (config_.motion_exit <= 0.0) return;
  // the camera turned away from these people: a query on the clipped sliver of such a box still
  // finds the edge of someone, and would report a box a few px wide for frames
  const Box image{0.0, 0.0, static_cast<double>(image_width), static_cast<double>(image_height)};
  std::vector<TrackQuery> kept;
  std::vector<double> kept_scores;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (ShareInside(tracks_[i].box, image) < config_.motion_exit) continue;
    kept.push_back(tracks_[i]);
    if (i < scores_.size()) kept_scores.push_back(scores_[i]);
  }
  tracks_ = std::move(kept);
  scores_ = std::move(kept_scores);
}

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
      if (!t.confirmed) {
        ++t.active_frames;
        t.confirmed = ReadyToConfirm(t, config_);
      }
    } else {
      if (!t.confirmed) continue;  // 5. a tentative track lost before confirmation
      t.active = false;
      t.inactive_frames += 1;
      if (t.inactive_frames > config_.n_reid) continue;
    }
    next.push_back(std::move(t));
    next_scores.push_back(outputs.tracks[i].score);
  }
  std::vector<bool> birth = BirthCandidates(outputs.boxes, config_);
  if (config_.adopt_iou > 0.0 || config_.reid_iou > 0.0)
    AssociateBoxQueries(outputs.boxes, config_, config_.match_min_px * outputs.input_px, &birth,
                        &next, &next_scores);
  const std::vector<Box> support =
      config_.support_iou > 0.0 ? SupportBoxes(outputs, config_) : std::vector<Box>{};
  if (config_.support_iou > 0.0)
    ApplyDetectionSupport(support, outputs.support_skipped, config_, &next, &next_scores);
  BirthTracks(outputs.boxes, support, birth, config_, &next_id_, &next, &next_scores);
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
