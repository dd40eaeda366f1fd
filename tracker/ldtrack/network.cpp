#include "tracker/ldtrack/network.h"

#include "common/error.h"
#include "tracker/ldtrack/box_ops.h"
#include "tracker/ldtrack/image_input.h"

namespace ldt::tracker::ldtrack {

LdTrackNetImpl::LdTrackNetImpl(const ModelConfig& config)
    : config_(config), schedule_(config.diffusion_steps) {
  sfen = register_module("sfen", Sfen(config));
  itrn = register_module("itrn", Itrn(config));
  lfen = register_module("lfen", Lfen(config.hidden_dim));
}

torch::Tensor LdTrackNetImpl::Preprocess(const cv::Mat& bgr, const torch::Device& device) const {
  return ImageToInput(bgr, config_.input_width, config_.input_height).to(device);
}

Memory LdTrackNetImpl::Encode(const torch::Tensor& image) {
  return sfen(image);
}

DecoderOutput LdTrackNetImpl::Decode(const Memory& memory, const torch::Tensor& noised_boxes,
                                     const TrackQueries& tracks, const torch::Tensor& t) {
  auto queries = lfen(noised_boxes);
  auto reference = noised_boxes;
  if (tracks.embeddings.defined() && tracks.embeddings.size(1) > 0) {
    queries = torch::cat({queries, tracks.embeddings}, 1);
    reference = torch::cat({reference, tracks.boxes}, 1);
  }
  return itrn(queries, reference, memory, t);
}

TrackQueries LdTrackNetImpl::NoTracks(const torch::Device& device) const {
  TrackQueries q;
  q.embeddings = torch::zeros({1, 0, config_.hidden_dim}, torch::TensorOptions().device(device));
  q.boxes = torch::zeros({1, 0, 4}, torch::TensorOptions().device(device));
  return q;
}

FramePrediction LdTrackNetImpl::Infer(const torch::Tensor& image, const TrackQueries& tracks,
                                      std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  return InferFromMemory(Encode(image), tracks, rng);
}

FramePrediction LdTrackNetImpl::InferFromMemory(const Memory& memory, const TrackQueries& tracks,
                                                std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  const torch::Device device = memory.tokens.device();
  const int64_t n_box = config_.inference_boxes > 0 ? config_.inference_boxes : config_.num_boxes;
  // x_S ~ N(0, I) in box-signal space
  auto x = SeededNormal(rng, {1, n_box, 4}).to(device);
  DecoderOutput out;
  for (const auto& [s, next] : schedule_.SamplingPairs(config_.sampling_steps)) {
    auto noised_boxes = SignalToBoxes(x, config_.signal_scale);
    auto t = torch::full({1}, static_cast<float>(s), torch::TensorOptions().device(device));
    out = Decode(memory, noised_boxes, tracks, t);
    auto x0 = BoxesToSignal(out.boxes.back().narrow(1, 0, n_box), config_.signal_scale);
    x = schedule_.DdimStep(x.clamp(-config_.signal_scale, config_.signal_scale), s, next, x0);
  }
  FramePrediction p;
  auto scores = torch::sigmoid(out.logits.back()[0]);
  auto boxes = out.boxes.back()[0];
  auto emb = out.embeddings[0];
  const int64_t n_track = scores.size(0) - n_box;
  p.box_scores = scores.narrow(0, 0, n_box);
  p.boxes = boxes.narrow(0, 0, n_box);
  p.box_embeddings = emb.narrow(0, 0, n_box);
  p.track_scores = scores.narrow(0, n_box, n_track);
  p.track_boxes = boxes.narrow(0, n_box, n_track);
  p.track_embeddings = emb.narrow(0, n_box, n_track);
  return p;
}

}  // namespace ldt::tracker::ldtrack
