#include "tracker/deepsort/deepsort_tracker.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.h"
#include "tracker/core/hungarian.h"
#include "tracker/kalman/chi_square.h"

namespace ldt::tracker {
namespace {

constexpr double kGatedCost = 1e5;  // deep_sort's INFTY_COST

std::vector<float> Normalised(const std::vector<float>& v) {
  double norm = 0.0;
  for (float x : v) norm += static_cast<double>(x) * x;
  norm = std::sqrt(norm);
  std::vector<float> out(v.size(), 0.0f);
  if (norm > 0.0)
    for (size_t k = 0; k < v.size(); ++k) out[k] = static_cast<float>(v[k] / norm);
  return out;
}

// application_util/preprocessing.py non_max_suppression(boxes, max_bbox_overlap, scores): indices
// of the surviving detections in pick order (descending score). Same arithmetic: corners
// x2 = x + w, areas (x2 - x1 + 1)(y2 - y1 + 1), overlap = intersection / area of the *other* box
// (not IoU), suppressed when overlap > max_overlap. np.argsort's ascending order is taken stable,
// so among equal scores the later detection is picked first.
std::vector<size_t> NonMaxSuppression(const std::vector<const Detection*>& dets,
                                      double max_overlap) {
  const size_t n = dets.size();
  std::vector<double> x1(n), y1(n), x2(n), y2(n), area(n);
  for (size_t k = 0; k < n; ++k) {
    const Box& b = dets[k]->box;
    x1[k] = b.left;
    y1[k] = b.top;
    x2[k] = b.width + b.left;
    y2[k] = b.height + b.top;
    area[k] = (x2[k] - x1[k] + 1) * (y2[k] - y1[k] + 1);
  }
  std::vector<size_t> idxs(n);
  for (size_t k = 0; k < n; ++k) idxs[k] = k;
  std::stable_sort(idxs.begin(), idxs.end(),
                   [&](size_t a, size_t b) { return dets[a]->score < dets[b]->score; });
  std::vector<size_t> pick;
  while (!idxs.empty()) {
    const size_t last = idxs.size() - 1;
    const size_t i = idxs[last];
    pick.push_back(i);
    std::vector<size_t> rest;
    for (size_t m = 0; m < last; ++m) {
      const size_t j = idxs[m];
      const double w = std::max(0.0, std::min(x2[i], x2[j]) - std::max(x1[i], x1[j]) + 1);
      const double h = std::max(0.0, std::min(y2[i], y2[j]) - std::max(y1[i], y1[j]) + 1);
      if (!((w * h) / area[j] > max_overlap)) rest.push_back(j);
    }
    idxs = std::move(rest);
  }
  return pick;
}

}  // namespace

void DeepSortConfig::Validate() const {
  ValidateFields(*this, "deepsort");
}

DeepSortTracker::DeepSortTracker(const DeepSortConfig& config, std::unique_ptr<Embedder> embedder)
    : config_(config), embedder_(std::move(embedder)) {
  config_.Validate();
}

void DeepSortTracker::Reset() {
  tracks_.clear();
  gallery_.clear();
  next_id_ = 1;
}

std::vector<DeepSortTracker::Candidate> DeepSortTracker::MakeCandidates(const FrameInput& frame) {
  // deep_sort_app.frame_callback: create_detections drops height < min_detection_height, then
  // confidence < min_confidence, then non_max_suppression keeps (and orders) the rest. Height <= 0
  // is dropped too (the reference would divide by it in to_xyah).
  std::vector<const Detection*> filtered;
  for (const Detection& d : frame.detections)
    if (!(d.box.height < config_.min_detection_height) && d.box.height > 0.0 &&
        d.score >= config_.min_detection_score)
      filtered.push_back(&d);
  std::vector<const Detection*> kept;
  for (size_t k : NonMaxSuppression(filtered, config_.nms_max_overlap)) kept.push_back(filtered[k]);
  // embeddings for detections that bring none, in one batch
  std::vector<Box> to_embed;
  for (const Detection* d : kept)
    if (d->embedding.empty()) to_embed.push_back(d->box);
  std::vector<std::vector<float>> computed;
  if (!to_embed.empty()) {
    if (frame.image == nullptr || embedder_ == nullptr)
      throw InputError("deepsort: frame " + std::to_string(frame.frame_index) +
                       " has detections without embeddings and no image/embedder to compute them");
    computed = embedder_->Embed(*frame.image, to_embed);
    LDT_CHECK(computed.size() == to_embed.size(), "embedder returned a wrong count");
  }
  std::vector<Candidate> out;
  size_t next = 0;
  for (const Detection* d : kept) {
    const std::vector<float>& raw = d->embedding.empty() ? computed[next++] : d->embedding;
    out.push_back(Candidate{d->box, BoxToXyah(d->box), Normalised(raw), d->score});
  }
  return out;
}

std::vector<double> DeepSortTracker::GatedAppearanceCost(
    const std::vector<Candidate>& dets, const std::vector<int>& track_indices,
    const std::vector<int>& detection_indices) const {
  const size_t nc = detection_indices.size();
  std::vector<double> cost(track_indices.size() * nc, kGatedCost);
  std::vector<XyahMeasurement> measurements;
  for (int d : detection_indices) measurements.push_back(dets[d].xyah);
  const double gate = ChiSquare95(config_.gate_only_position ? 2 : 4);
  // candidate features as columns (dim x nc)
  const int dim = nc > 0 ? static_cast<int>(dets[detection_indices[0]].feature.size()) : 0;
  Eigen::MatrixXf features(dim, static_cast<Eigen::Index>(nc));
  for (size_t c = 0; c < nc; ++c) {
    const std::vector<float>& f = dets[detection_indices[c]].feature;
    LDT_CHECK(static_cast<int>(f.size()) == dim, "embedding sizes differ in one frame");
    features.col(static_cast<Eigen::Index>(c)) = Eigen::Map<const Eigen::VectorXf>(f.data(), dim);
  }
  for (size_t r = 0; r < track_indices.size(); ++r) {
    const KalmanTrack& t = tracks_[track_indices[r]];
    // nearest-neighbour cosine distance to the track's gallery: 1 - max_k <g_k, f>
    const auto it = gallery_.find(t.id);
    if (it != gallery_.end() && it->second.cols() > 0) {
      LDT_CHECK(it->second.rows() == dim,
                "embedding size changed: " << it->second.rows() << " vs " << dim);
      const Eigen::RowVectorXf best = (it->second.transpose() * features).colwise().maxCoeff();
      for (size_t c = 0; c < nc; ++c)
        cost[r * nc + c] = 1.0 - static_cast<double>(best(static_cast<Eigen::Index>(c)));
    }
    // Mahalanobis gate on the motion
    const std::vector<double> maha =
        filter_.GatingDistance(t.gaussian, measurements, config_.gate_only_position);
    for (size_t c = 0; c < nc; ++c)
      if (maha[c] > gate) cost[r * nc + c] = kGatedCost;
  }
  return cost;
}

std::vector<double> DeepSortTracker::IoUCost(const std::vector<Candidate>& dets,
                                             const std::vector<int>& track_indices,
                                             const std::vector<int>& detection_indices) const {
  const size_t nc = detection_indices.size();
  std::vector<double> cost(track_indices.size() * nc, kGatedCost);
  for (size_t r = 0; r < track_indices.size(); ++r) {
    const KalmanTrack& t = tracks_[track_indices[r]];
    if (t.time_since_update > 1) continue;
    const Box box = XyahToBox(t.gaussian.mean);
    for (size_t c = 0; c < nc; ++c)
      cost[r * nc + c] = 1.0 - IoU(box, dets[detection_indices[c]].box);
  }
  return cost;
}

void DeepSortTracker::MinCostMatching(const std::vector<double>& cost_in, double max_distance,
                                      const std::vector<int>& track_indices,
                                      std::vector<int>* detection_indices, Matches* matches,
                                      std::vector<int>* unmatched_tracks) const {
  const int rows = static_cast<int>(track_indices.size());
  const int cols = static_cast<int>(detection_indices->size());
  if (rows == 0 || cols == 0) {
    unmatched_tracks->insert(unmatched_tracks->end(), track_indices.begin(), track_indices.end());
    return;
  }
  // entries above the gate become max_distance + 1e-5, then the full assignment is filtered
  std::vector<double> cost = cost_in;
  for (double& c : cost)
    if (c > max_distance) c = max_distance + 1e-5;
  const Assignment pairs = SolveAssignment(cost, rows, cols);  // scipy order: sorted by row
  // the reference's list order, which decides the order new tracks are born (their ids) and the
  // column order of the next stage: first the columns / rows the assignment left out (in index
  // order), then the assigned pairs over max_distance (in row order)
  std::vector<char> row_assigned(rows, 0), col_assigned(cols, 0);
  for (const auto& [r, c] : pairs) row_assigned[r] = col_assigned[c] = 1;
  std::vector<int> still_free;
  for (int c = 0; c < cols; ++c)
    if (!col_assigned[c]) still_free.push_back((*detection_indices)[c]);
  for (int r = 0; r < rows; ++r)
    if (!row_assigned[r]) unmatched_tracks->push_back(track_indices[r]);
  for (const auto& [r, c] : pairs) {
    if (cost[static_cast<size_t>(r) * cols + c] > max_distance) {
      unmatched_tracks->push_back(track_indices[r]);
      still_free.push_back((*detection_indices)[c]);
    } else {
      matches->emplace_back(track_indices[r], (*detection_indices)[c]);
    }
  }
  *detection_indices = std::move(still_free);
}

// One frame of deep_sort's Tracker.predict and Tracker.update, in their steps.
std::vector<Track> DeepSortTracker::Update(const FrameInput& frame) {
  const std::vector<Candidate> dets = MakeCandidates(frame);
  // predict every track one frame ahead
  for (KalmanTrack& t : tracks_) {
    t.gaussian = filter_.Predict(t.gaussian);
    ++t.age;
    ++t.time_since_update;
  }
  std::vector<int> free_dets(dets.size());
  for (size_t d = 0; d < dets.size(); ++d) free_dets[d] = static_cast<int>(d);
  Matches matches;
  std::vector<int> unmatched_tracks;
  Associate(dets, &free_dets, &matches, &unmatched_tracks);
  ApplyMatches(dets, matches, unmatched_tracks, free_dets);
  UpdateGallery();

  // report confirmed tracks seen within max_output_time_since_update frames
  std::vector<Track> out;
  for (const KalmanTrack& t : tracks_)
    if (t.state == TrackState::kConfirmed &&
        t.time_since_update <= config_.max_output_time_since_update)
      out.push_back(Track{t.id, XyahToBox(t.gaussian.mean), t.score});
  return out;
}

// the matching cascade (linear_assignment.matching_cascade), then IoU matching of unconfirmed
// tracks and confirmed ones missed only this frame; *free_dets keeps the unmatched candidates
void DeepSortTracker::Associate(const std::vector<Candidate>& dets, std::vector<int>* free_dets_out,
                                Matches* matches_out, std::vector<int>* unmatched_out) const {
  std::vector<int>& free_dets = *free_dets_out;
  Matches& matches = *matches_out;
  std::vector<int>& unmatched_tracks = *unmatched_out;
  // matching cascade (linear_assignment.matching_cascade): confirmed tracks by time since update
  // 1..max_age, on the cosine distance gated by the Mahalanobis distance (gate_cost_matrix). As the
  // reference, not the paper: the cost is the appearance distance alone (lambda = 0).
  std::vector<int> confirmed, unconfirmed;
  for (int k = 0; k < static_cast<int>(tracks_.size()); ++k)
    (tracks_[k].state == TrackState::kConfirmed ? confirmed : unconfirmed).push_back(k);
  for (int level = 0; level < config_.max_age && !free_dets.empty(); ++level) {
    std::vector<int> level_tracks;
    for (int k : confirmed)
      if (tracks_[k].time_since_update == 1 + level) level_tracks.push_back(k);
    if (level_tracks.empty()) continue;
    std::vector<int> ignored;
    MinCostMatching(GatedAppearanceCost(dets, level_tracks, free_dets), config_.max_cosine_distance,
                    level_tracks, &free_dets, &matches, &ignored);
  }
  std::set<int> matched_a;
  for (const auto& m : matches) matched_a.insert(m.first);

  // IoU matching of unconfirmed tracks and confirmed ones missed only this frame
  std::vector<int> iou_candidates = unconfirmed;
  for (int k : confirmed) {
    if (matched_a.count(k)) continue;
    (tracks_[k].time_since_update == 1 ? iou_candidates : unmatched_tracks).push_back(k);
  }
  MinCostMatching(IoUCost(dets, iou_candidates, free_dets), config_.max_iou_distance,
                  iou_candidates, &free_dets, &matches, &unmatched_tracks);
}

// matched tracks are updated, missed ones marked (deleted when tentative or too old), and a new
// track starts per free candidate
void DeepSortTracker::ApplyMatches(const std::vector<Candidate>& dets, const Matches& matches,
                                   const std::vector<int>& unmatched_tracks,
                                   const std::vector<int>& free_dets) {
  for (const auto& [k, d] : matches) {
    KalmanTrack& t = tracks_[k];
    t.gaussian = filter_.Update(t.gaussian, dets[d].xyah);
    t.new_features.push_back(dets[d].feature);
    ++t.hits;
    t.time_since_update = 0;
    t.score = dets[d].score;
    if (t.state == TrackState::kTentative && t.hits >= config_.n_init)
      t.state = TrackState::kConfirmed;
  }
  for (int k : unmatched_tracks) {
    KalmanTrack& t = tracks_[k];
    if (t.state == TrackState::kTentative || t.time_since_update > config_.max_age)
      t.state = TrackState::kDeleted;
  }
  for (int d : free_dets) {
    KalmanTrack t;
    t.gaussian = filter_.Initiate(dets[d].xyah);
    t.id = next_id_++;
    t.score = dets[d].score;
    t.new_features.push_back(dets[d].feature);
    tracks_.push_back(std::move(t));
  }
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [](const KalmanTrack& t) { return t.state == TrackState::kDeleted; }),
      tracks_.end());
}

// gallery update (partial_fit): confirmed tracks hand over their new features
void DeepSortTracker::UpdateGallery() {
  std::map<int, Eigen::MatrixXf> gallery;
  for (KalmanTrack& t : tracks_) {
    if (t.state != TrackState::kConfirmed) continue;
    Eigen::MatrixXf& g = gallery_[t.id];
    if (!t.new_features.empty()) {
      const int dim = static_cast<int>(t.new_features[0].size());
      const int old_n = static_cast<int>(g.cols());
      const int add = static_cast<int>(t.new_features.size());
      const int keep = std::min(old_n, std::max(0, config_.gallery_budget - add));
      const int skip = std::max(0, add - config_.gallery_budget);  // more new than the budget
      Eigen::MatrixXf merged(dim, keep + add - skip);
      if (keep > 0) merged.leftCols(keep) = g.rightCols(keep);
      for (int k = skip; k < add; ++k)
        merged.col(keep + k - skip) =
            Eigen::Map<const Eigen::VectorXf>(t.new_features[k].data(), dim);
      g = std::move(merged);
    }
    t.new_features.clear();
    gallery[t.id] = std::move(g);
  }
  gallery_ = std::move(gallery);
}

}  // namespace ldt::tracker
