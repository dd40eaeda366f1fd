#include "tracker/ldtrack/set_loss.h"

#include <algorithm>
#include <map>

#include "common/error.h"
#include "tracker/core/hungarian.h"
#include "tracker/ldtrack/box_ops.h"

namespace ldt::tracker::ldtrack {

std::vector<int> MatchQueries(const torch::Tensor& logits, const torch::Tensor& boxes,
                              const FrameTargets& targets, const std::vector<int>& track_ids,
                              int n_box, const TrainConfig& config) {
  torch::NoGradGuard no_grad;
  const int64_t n = logits.size(0);
  const int64_t m = static_cast<int64_t>(targets.ids.size());
  LDT_CHECK(n == n_box + static_cast<int64_t>(track_ids.size()), "query count " << n);
  std::vector<int> match(n, -1);
  std::vector<bool> used(m, false);
  // subset Y_1: track queries take the ground truth of their own identity
  std::map<int, int> index_of_id;
  for (int64_t g = 0; g < m; ++g) index_of_id[targets.ids[g]] = static_cast<int>(g);
  for (size_t j = 0; j < track_ids.size(); ++j) {
    auto it = index_of_id.find(track_ids[j]);
    if (track_ids[j] < 0 || it == index_of_id.end() || used[it->second]) continue;
    match[n_box + j] = it->second;
    used[it->second] = true;
  }
  // subset Y_2: Hungarian between the remaining ground truth and the box queries
  std::vector<int64_t> rest;
  for (int64_t g = 0; g < m; ++g) {
    if (!used[g]) rest.push_back(g);
  }
  if (rest.empty() || n_box == 0) return match;
  auto gt = targets.boxes.index_select(0, torch::tensor(rest)).to(torch::kFloat).cpu();
  auto prob = torch::sigmoid(logits.narrow(0, 0, n_box)).to(torch::kFloat).cpu();
  auto pred = boxes.narrow(0, 0, n_box).to(torch::kFloat).cpu();
  const double a = config.focal_alpha, gamma = config.focal_gamma;
  auto neg = (1 - a) * prob.pow(gamma) * -(1 - prob + 1e-8).log();
  auto pos = a * (1 - prob).pow(gamma) * -(prob + 1e-8).log();
  auto cost_class = (pos - neg).unsqueeze(0).expand({static_cast<int64_t>(rest.size()), n_box});
  auto cost_l1 = torch::cdist(gt, pred, 1.0);
  auto cost_giou = -PairwiseGiou(CxcywhToXyxy(gt), CxcywhToXyxy(pred));
  auto cost =
      (config.cost_class * cost_class + config.cost_l1 * cost_l1 + config.cost_giou * cost_giou)
          .to(torch::kDouble)
          .contiguous();
  std::vector<double> flat(cost.data_ptr<double>(), cost.data_ptr<double>() + cost.numel());
  const Assignment pairs = SolveAssignment(flat, static_cast<int>(rest.size()), n_box);
  for (const auto& [row, col] : pairs) match[col] = static_cast<int>(rest[row]);
  return match;
}

std::vector<int> AddExtraPositives(const torch::Tensor& boxes, const FrameTargets& targets,
                                   const std::vector<int>& match, int n_box,
                                   const TrainConfig& config) {
  const int64_t m = static_cast<int64_t>(targets.ids.size());
  if (config.extra_positives <= 0 || m == 0 || n_box == 0) return match;
  torch::NoGradGuard no_grad;
  std::vector<bool> open_gt(m, false);  // matched to a box query by the Hungarian step
  for (int q = 0; q < n_box; ++q) {
    if (match[q] >= 0) open_gt[match[q]] = true;
  }
  auto iou = PairwiseIou(CxcywhToXyxy(boxes.narrow(0, 0, n_box).to(torch::kFloat).cpu()),
                         CxcywhToXyxy(targets.boxes.to(torch::kFloat).cpu()));  // [n_box, M]
  const auto [best_iou_t, best_gt_t] = iou.max(1);  // each query's most-overlapped GT
  const auto best_iou = best_iou_t.contiguous(), best_gt = best_gt_t.contiguous();
  const float* best_v = best_iou.data_ptr<float>();
  const int64_t* best_g = best_gt.data_ptr<int64_t>();
  std::vector<std::vector<std::pair<float, int>>> candidates(m);  // per GT: (IoU, query)
  for (int q = 0; q < n_box; ++q) {
    if (match[q] < 0 && open_gt[best_g[q]] && best_v[q] >= config.extra_positive_iou) {
      candidates[best_g[q]].emplace_back(best_v[q], q);
    }
  }
  std::vector<int> result = match;
  for (int64_t g = 0; g < m; ++g) {
    auto& c = candidates[g];
    std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    const size_t keep = std::min<size_t>(c.size(), static_cast<size_t>(config.extra_positives));
    for (size_t i = 0; i < keep; ++i) result[c[i].second] = static_cast<int>(g);
  }
  return result;
}

LossParts SetPredictionLoss(const torch::Tensor& logits, const torch::Tensor& boxes,
                            const FrameTargets& targets, const std::vector<int>& match,
                            const TrainConfig& config) {
  const int64_t n = logits.size(0);
  const double num_gt = std::max<double>(1.0, static_cast<double>(targets.ids.size()));
  std::vector<int64_t> query_index, gt_index;
  std::vector<float> labels(n, 0.0f);
  for (int64_t q = 0; q < n; ++q) {
    if (match[q] < 0) continue;
    labels[q] = 1.0f;
    query_index.push_back(q);
    gt_index.push_back(match[q]);
  }
  const auto is_positive = torch::tensor(labels).to(logits.device());
  auto target = is_positive.clone();  // 1 for a matched query, 0 for background
  auto loss_l1 = torch::zeros({}, logits.options());
  auto loss_giou = torch::zeros({}, logits.options());
  if (!query_index.empty()) {
    auto qi = torch::tensor(query_index).to(logits.device());
    auto gi = torch::tensor(gt_index).to(logits.device());
    auto pred = boxes.index_select(0, qi);
    auto gt = targets.boxes.to(boxes.device()).index_select(0, gi);
    loss_l1 = (pred - gt).abs().sum() / num_gt;
    loss_giou = (1 - ElementwiseGiou(CxcywhToXyxy(pred), CxcywhToXyxy(gt))).sum() / num_gt;
    if (config.quality_weight > 0.0) {  // IoU-aware class targets, the IoU without gradient
      torch::NoGradGuard no_grad;
      auto iou = ElementwiseIou(CxcywhToXyxy(pred.detach()), CxcywhToXyxy(gt)).clamp_min(0);
      target.index_put_(
          {qi},
          (1.0 - config.quality_weight + config.quality_weight * iou).to(target.scalar_type()));
    }
  }
  // sigmoid focal loss over every query (quality focal loss for soft targets)
  auto p = torch::sigmoid(logits);
  auto ce = torch::binary_cross_entropy_with_logits(logits, target, {}, {}, at::Reduction::None);
  auto alpha_t = config.focal_alpha * is_positive + (1 - config.focal_alpha) * (1 - is_positive);
  auto loss_class = (alpha_t * ce * (target - p).abs().pow(config.focal_gamma)).sum() / num_gt;
  LossParts parts;
  parts.total =
      config.cost_class * loss_class + config.cost_l1 * loss_l1 + config.cost_giou * loss_giou;
  parts.classification = loss_class.item<double>();
  parts.l1 = loss_l1.item<double>();
  parts.giou = loss_giou.item<double>();
  return parts;
}

}  // namespace ldt::tracker::ldtrack
