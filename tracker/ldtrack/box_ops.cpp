#include "tracker/ldtrack/box_ops.h"

#include <algorithm>

namespace ldt::tracker::ldtrack {

torch::Tensor CxcywhToXyxy(const torch::Tensor& b) {
  auto c = b.unbind(-1);
  return torch::stack({c[0] - 0.5 * c[2], c[1] - 0.5 * c[3], c[0] + 0.5 * c[2], c[1] + 0.5 * c[3]},
                      -1);
}

torch::Tensor XyxyToCxcywh(const torch::Tensor& b) {
  auto c = b.unbind(-1);
  return torch::stack({(c[0] + c[2]) * 0.5, (c[1] + c[3]) * 0.5, c[2] - c[0], c[3] - c[1]}, -1);
}

namespace {

// IoU and union area of broadcastable xyxy tensors a [..., 4], b [..., 4]
std::pair<torch::Tensor, torch::Tensor> IouAndUnion(const torch::Tensor& a,
                                                    const torch::Tensor& b) {
  auto area_a = (a.select(-1, 2) - a.select(-1, 0)).clamp_min(0) *
                (a.select(-1, 3) - a.select(-1, 1)).clamp_min(0);
  auto area_b = (b.select(-1, 2) - b.select(-1, 0)).clamp_min(0) *
                (b.select(-1, 3) - b.select(-1, 1)).clamp_min(0);
  auto lt = torch::max(a.narrow(-1, 0, 2), b.narrow(-1, 0, 2));
  auto rb = torch::min(a.narrow(-1, 2, 2), b.narrow(-1, 2, 2));
  auto wh = (rb - lt).clamp_min(0);
  auto inter = wh.select(-1, 0) * wh.select(-1, 1);
  auto uni = area_a + area_b - inter;
  return {inter / uni.clamp_min(1e-7), uni};
}

// giou of broadcastable xyxy tensors a [..., 4], b [..., 4]
torch::Tensor Giou(const torch::Tensor& a, const torch::Tensor& b) {
  auto [iou, uni] = IouAndUnion(a, b);
  auto lt2 = torch::min(a.narrow(-1, 0, 2), b.narrow(-1, 0, 2));
  auto rb2 = torch::max(a.narrow(-1, 2, 2), b.narrow(-1, 2, 2));
  auto wh2 = (rb2 - lt2).clamp_min(0);
  auto hull = wh2.select(-1, 0) * wh2.select(-1, 1);
  return iou - (hull - uni) / hull.clamp_min(1e-7);
}

}  // namespace

torch::Tensor PairwiseGiou(const torch::Tensor& a, const torch::Tensor& b) {
  return Giou(a.unsqueeze(1), b.unsqueeze(0));
}

torch::Tensor ElementwiseGiou(const torch::Tensor& a, const torch::Tensor& b) {
  return Giou(a, b);
}

torch::Tensor PairwiseIou(const torch::Tensor& a, const torch::Tensor& b) {
  return IouAndUnion(a.unsqueeze(1), b.unsqueeze(0)).first;
}

torch::Tensor ElementwiseIou(const torch::Tensor& a, const torch::Tensor& b) {
  return IouAndUnion(a, b).first;
}

torch::Tensor InverseSigmoid(const torch::Tensor& x, double eps) {
  auto y = x.clamp(eps, 1.0 - eps);
  return torch::log(y / (1.0 - y));
}

Box CxcywhToBox(const torch::Tensor& cxcywh) {
  const auto b = cxcywh.to(torch::kCPU).to(torch::kDouble).contiguous();
  const double* v = b.data_ptr<double>();
  return Box{v[0] - 0.5 * v[2], v[1] - 0.5 * v[3], v[2], v[3]};
}

Box NormalisedBoxToPixels(const float* b, int width, int height) {
  const double x1 = std::clamp(b[0] - 0.5 * b[2], 0.0, 1.0) * width;
  const double y1 = std::clamp(b[1] - 0.5 * b[3], 0.0, 1.0) * height;
  const double x2 = std::clamp(b[0] + 0.5 * b[2], 0.0, 1.0) * width;
  const double y2 = std::clamp(b[1] + 0.5 * b[3], 0.0, 1.0) * height;
  return Box::FromCorners(x1, y1, x2, y2);
}

torch::Tensor TrackReferenceBoxes(const std::vector<Box>& boxes, int width, int height) {
  const int64_t n = static_cast<int64_t>(boxes.size());
  auto out = torch::empty({n, 4});
  for (int64_t i = 0; i < n; ++i) {
    float* b = out.data_ptr<float>() + 4 * i;
    b[0] = static_cast<float>(boxes[i].CenterX() / width);
    b[1] = static_cast<float>(boxes[i].CenterY() / height);
    b[2] = static_cast<float>(boxes[i].width / width);
    b[3] = static_cast<float>(boxes[i].height / height);
  }
  return out.clamp(1e-4, 1.0);
}

torch::Tensor ClipTrackReferenceBoxes(const torch::Tensor& cxcywh, int width, int height) {
  auto b = cxcywh.detach().to(torch::kCPU).to(torch::kFloat).contiguous().view({-1, 4});
  std::vector<Box> px;
  px.reserve(b.size(0));
  for (int64_t i = 0; i < b.size(0); ++i) {
    px.push_back(NormalisedBoxToPixels(b.data_ptr<float>() + 4 * i, width, height));
  }
  return TrackReferenceBoxes(px, width, height).to(cxcywh.device());
}

}  // namespace ldt::tracker::ldtrack
