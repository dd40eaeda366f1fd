#pragma once
// The set prediction loss of paper Sec. 3.2.4 (eq. 11-13) with the matching of Fig. 3: a track
// query is matched to the ground truth of its own identity (or to background if that person is
// gone or the query is a false track); the remaining ground truth is matched to the box queries
// by the Hungarian algorithm (ldt::tracker::SolveAssignment) with cost
// lambda_cls * focal cost + lambda_L1 * L1 + lambda_GIoU * (-GIoU). Loss: focal classification over
// all queries plus L1 and GIoU over matched pairs, normalised by the number of ground-truth boxes.
#include <torch/torch.h>

#include <vector>

#include "tracker/ldtrack/config.h"

namespace ldt::tracker::ldtrack {

/// Ground truth of one frame: normalised cxcywh boxes and their identities.
struct FrameTargets {
  torch::Tensor boxes;   // [M, 4]
  std::vector<int> ids;  // M identities
};

/// Loss value (differentiable) and its parts (for logging).
struct LossParts {
  torch::Tensor total;
  double classification = 0.0;
  double l1 = 0.0;
  double giou = 0.0;
};

/// For one image: logits [N], boxes [N, 4] with N = n_box + track_ids.size() (box queries
/// first); track_ids[j] is the identity carried by track query j (-1 for a false track).
/// Returns, per query, the matched ground-truth index or -1 (background).
std::vector<int> MatchQueries(const torch::Tensor& logits, const torch::Tensor& boxes,
                              const FrameTargets& targets, const std::vector<int>& track_ids,
                              int n_box, const TrainConfig& config);

/// One-to-many labels for the loss (train.extra_positives, train.extra_positive_iou): `match` from
/// MatchQueries plus, for each ground truth matched to a box query (index < n_box), up to
/// extra_positives unmatched box queries whose boxes [N, 4] (normalised cxcywh) overlap it by IoU
/// >= extra_positive_iou, the highest IoU first; a query goes to the ground truth it overlaps
/// most. Ground truth held by a track query gets none (its box queries stay background). Returns
/// `match` unchanged when extra_positives is 0.
std::vector<int> AddExtraPositives(const torch::Tensor& boxes, const FrameTargets& targets,
                                   const std::vector<int>& match, int n_box,
                                   const TrainConfig& config);

/// Loss of one decoder layer's outputs given the matching (several queries may share a ground
/// truth). The class target of a matched query is 1 - q + q * IoU with q = train.quality_weight
/// (the IoU without gradient) and the focal term is alpha_t * BCE * |target - p|^gamma, which is
/// the sigmoid focal loss when q is 0.
LossParts SetPredictionLoss(const torch::Tensor& logits, const torch::Tensor& boxes,
                            const FrameTargets& targets, const std::vector<int>& match,
                            const TrainConfig& config);

}  // namespace ldt::tracker::ldtrack
