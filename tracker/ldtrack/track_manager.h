#pragma once
// LDTrack's track management (paper eq. 4-5, TrackFormer's rules) on plain per-frame model
// outputs, so that tests can script outputs and a tuning tool can re-run only this step.
//
// Per frame, in order:
//  0. with motion_compensation, LdTracker first moves every live track's box by the camera's image
//     motion since the last frame (CompensateMotion), so steps 1-6 see each track where the
//     camera now sees its person; with motion_exit, a track moved out of the frame is forgotten.
//  1. track queries: an active track stays active if its score >= sigma_cls, else it becomes
//     inactive (keeping its last box and embedding); an inactive track is reactivated if its
//     score > sigma_cls.
//  2. NMS among the (re)activated tracks: a track whose box has IoU >= sigma_iou with a
//     higher-scoring one becomes inactive. With active_first = 1 (off by default, as in the
//     paper) the tracks active in the last frame go first, and a reactivated track survives only
//     where none of the kept active tracks overlaps it at IoU >= sigma_iou. With
//     continuity_first = 1 (off by default) the NMS ranks tracks by the IoU of the new box with
//     the track's reference box instead of by score: of two tracks on one person, the one whose
//     query stayed in place keeps it, and the one that jumped onto that person is deactivated.
//  3. inactive tracks count their inactive frames; a track inactive for more than n_reid frames
//     is removed.
//  3b. with adopt_iou > 0 (TransTrack's track-to-detection matching; off by default, as in the
//     paper) the box queries that could start a track, after NMS among them at sigma_iou, are
//     matched one to one to the active tracks by IoU (>= adopt_iou): a matched track takes the box
//     query's box and keeps its own embedding and score. With reid_iou > 0 the inactive tracks'
//     last boxes are then matched to the remaining ones (>= reid_iou): a matched track is
//     reactivated with the box query's box, embedding and score. A matched box query starts no
//     track. This keeps the id of a person whose track query lags behind a fast image motion.
//     With match_min_px > 0 both matches take the IoU of boxes grown to at least that many px of
//     the network's input (FrameOutputs::input_px), so a far person's drifted track still matches.
//  4. box queries with score > max(sigma_cls, sigma_birth), by descending score, start new tracks
//     unless their box has IoU >= sigma_iou with an active track or an already accepted new box,
//     or (birth_ioa > 0) has at least that share of its area inside an active track's box; with
//     birth_support such a box (every box, when birth_ioa is 0) starts a track after all when a
//     support box overlaps it at IoU >= support_iou (and, with birth_support_frames N > 1, stays
//     tentative until supported in N frames).
//  5. a new track is tentative until it has been active in birth_frames consecutive frames; a
//     tentative track that turns inactive is removed at once; only confirmed tracks are reported.
//     (sigma_birth 0 and birth_frames 1, the defaults, are the paper's rule.)
//  5b. with support_iou > 0, an active track that no support box (FrameOutputs::support, a
//     detection pass without track queries) with score > sigma_cls overlaps at
//     IoU >= support_iou in support_frames consecutive frames (counted across inactive spells,
//     reset by support) becomes inactive; so a track query that drifted onto the background or
//     stayed where a person left ends as a detector-fed track would. (0, the default: the
//     paper's rule.) With support_hold such a track is kept, unreported, while its own query
//     scores, and is reported again with its id once supported; with support_score a track
//     whose own query scores above it supports itself in that frame. With support_every N > 1
//     support is checked in every Nth frame only (FrameOutputs::support_skipped in the others),
//     a failed check counting N frames.
//  6. with motion_prior > 0 each track keeps its image velocity (an EMA of the centre's
//     displacement per frame) and its next track query is placed ahead of its last box
//     (ReferenceBox); 0, the default, feeds the last box as the paper does.
// Ids start at 1 and are never reused.
#include <cstdint>
#include <vector>

#include "tracker/core/box.h"
#include "tracker/ldtrack/config.h"
#include "tracker/motion/camera_motion.h"

namespace ldt::tracker::ldtrack {

/// One decoder output: box in image px, person probability, the query's output embedding.
struct QueryOutput {
  Box box;
  double score = 0.0;
  std::vector<float> embedding;  // D floats (may be empty in scripted tests)
};

/// The network outputs of one frame: box queries (N_bx) and track queries in the order of
/// TrackManager::Queries() at the time of the call.
struct FrameOutputs {
  std::vector<QueryOutput> boxes;
  std::vector<QueryOutput> tracks;
  /// With support_iou > 0: the box queries of a detection pass without track queries (they find
  /// every person, where the tracking pass's box queries find only new ones), in image px.
  std::vector<QueryOutput> support;
  /// With support_iou > 0: true in a frame the support pass did not run (support_every > 1), so
  /// support is not checked and every track keeps its unsupported count.
  bool support_skipped = false;
  /// Frame px per px of the network's input (frame width / model.input_width); sizes given in
  /// px of the input (match_min_px) are multiplied by it.
  double input_px = 1.0;
};

/// A live track (active or inactive) as fed to the next frame's decoder.
struct TrackQuery {
  int id = 0;
  Box box;                       // last box, px
  std::vector<float> embedding;  // last output embedding
  bool active = true;
  int inactive_frames = 0;     // consecutive frames spent inactive
  int active_frames = 1;       // consecutive frames active since birth (tentative tracks)
  bool confirmed = true;       // reported (active for birth_frames frames)
  double vx = 0.0, vy = 0.0;   // box centre velocity, px/frame (EMA over its active frames)
  int unsupported_frames = 0;  // consecutive active frames no support box overlapped it
  int support_needed = 0;      // supported frames still needed to be confirmed (birth_support)
};

/// The reference box of a track query for the next frame: its last box moved by motion_prior times
/// its velocity per frame since that box (1 + inactive_frames); px, not clipped.
Box ReferenceBox(const TrackQuery& query, double motion_prior);

/// A track reported for the current frame.
struct ManagedTrack {
  int id = 0;
  Box box;
  double score = 0.0;
};

class TrackManager {
 public:
  explicit TrackManager(const TrackManagementConfig& config);
  /// Live tracks, active and inactive, in creation order: the track queries of the next frame.
  const std::vector<TrackQuery>& Queries() const { return tracks_; }
  /// Applies one frame's outputs (outputs.tracks.size() must equal Queries().size()) and returns
  /// the active confirmed tracks, by ascending id.
  std::vector<ManagedTrack> Step(const FrameOutputs& outputs);
  /// Moves every live track's box (active and inactive; px of the last frame) by `motion` into
  /// the next frame's px, before that frame's queries are built (velocities are kept). With
  /// motion_exit > 0, a track whose moved box keeps less than that share of its area inside the
  /// `image_width` x `image_height` px frame has left the camera's view and is forgotten.
  void CompensateMotion(const ImageMotion& motion, int image_width, int image_height);
  /// Forgets every track; ids start again at 1.
  void Reset();

 private:
  TrackManagementConfig config_;
  std::vector<TrackQuery> tracks_;
  std::vector<double> scores_;  // score of each track in the last step
  int next_id_ = 1;
};

}  // namespace ldt::tracker::ldtrack
