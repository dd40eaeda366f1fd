#include "tracker/ldtrack/trainer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "tracker/core/box.h"
#include "tracker/ldtrack/box_ops.h"
#include "tracker/ldtrack/diffusion.h"
#include "tracker/ldtrack/hard_negatives.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::tracker::ldtrack {
namespace fs = std::filesystem;
namespace {

torch::Tensor StringToTensor(const std::string& s) {
  auto t = torch::empty({static_cast<int64_t>(s.size())}, torch::kUInt8);
  std::memcpy(t.data_ptr<uint8_t>(), s.data(), s.size());
  return t;
}

std::string TensorToString(const torch::Tensor& t) {
  auto c = t.contiguous();
  return std::string(reinterpret_cast<const char*>(c.data_ptr<uint8_t>()), c.numel());
}

// throws TrainingDiverged when any decoder layer produced NaN or inf
void CheckFinite(const DecoderOutput& out) {
  for (size_t l = 0; l < out.logits.size(); ++l) {
    if (!torch::isfinite(out.logits[l]).all().item<bool>() ||
        !torch::isfinite(out.boxes[l]).all().item<bool>()) {
      throw TrainingDiverged(
          "network outputs are not finite (NaN or inf); stopping, the last good checkpoint is "
          "kept");
    }
  }
}

// a hard-negative box overlaps every person by less than this (a detection at IoU < 0.5 is a
// false positive in MOTA)
constexpr double kHardNegativeMaxIou = 0.5;

}  // namespace

std::vector<int64_t> SampleFalseTracks(int true_tracks, std::vector<int64_t> unmatched,
                                       double false_prob, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int64_t> drawn;
  for (int t = 0; t < true_tracks && !unmatched.empty(); ++t) {
    if (u(rng) >= false_prob) continue;
    const size_t k = std::uniform_int_distribution<size_t>(0, unmatched.size() - 1)(rng);
    drawn.push_back(unmatched[k]);
    unmatched.erase(unmatched.begin() + static_cast<std::ptrdiff_t>(k));  // without replacement
  }
  return drawn;
}

torch::Tensor JitterTrackReferenceBoxes(const torch::Tensor& cxcywh, double jitter,
                                        std::mt19937_64& rng) {
  if (jitter <= 0.0) return cxcywh;
  auto b = cxcywh.detach().to(torch::kCPU).to(torch::kFloat).contiguous().view({-1, 4}).clone();
  std::normal_distribution<double> n(0.0, jitter);
  float* p = b.data_ptr<float>();
  for (int64_t i = 0; i < b.size(0); ++i, p += 4) {
    const double dx = n(rng), dy = n(rng), sw = n(rng), sh = n(rng);
    p[0] = static_cast<float>(p[0] + dx * p[2]);
    p[1] = static_cast<float>(p[1] + dy * p[3]);
    p[2] = static_cast<float>(p[2] * std::exp(sw));
    p[3] = static_cast<float>(p[3] * std::exp(sh));
  }
  return b.to(cxcywh.device());
}

Trainer::Trainer(const LdTrackConfig& config, const torch::Device& device)
    : config_(config), device_(device), rng_(config.train.seed) {
  config_.Validate();
  torch::manual_seed(config_.train.seed);
  net_ = LdTrackNet(config_.model);
  net_->to(device_);
  net_->train();
  std::vector<torch::Tensor> backbone = net_->sfen->backbone->parameters();
  std::vector<torch::Tensor> rest;
  for (const auto& item : net_->named_parameters()) {
    if (item.key().rfind("sfen.backbone.", 0) != 0) rest.push_back(item.value());
  }
  if (config_.train.heatmap_weight > 0.0) {
    heatmap_ = CentreHeatmapHead(config_.model.hidden_dim);
    heatmap_->to(device_);
    heatmap_->train();
    for (const torch::Tensor& p : heatmap_->parameters()) rest.push_back(p);
  }
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(backbone, std::make_unique<torch::optim::AdamWOptions>(
                                    torch::optim::AdamWOptions(config_.train.lr_backbone)
                                        .weight_decay(config_.train.weight_decay)));
  groups.emplace_back(
      rest,
      std::make_unique<torch::optim::AdamWOptions>(
          torch::optim::AdamWOptions(config_.train.lr).weight_decay(config_.train.weight_decay)));
  optimizer_ = std::make_unique<torch::optim::AdamW>(
      groups,
      torch::optim::AdamWOptions(config_.train.lr).weight_decay(config_.train.weight_decay));
}

TrainingTrackQueries Trainer::SelectTrackQueries(const torch::Tensor& boxes,
                                                 const std::vector<int>& match,
                                                 const FrameTargets& targets) {
  const TrainConfig& c = config_.train;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TrainingTrackQueries result;
  std::vector<int64_t> unmatched;
  for (size_t q = 0; q < match.size(); ++q) {
    if (match[q] < 0) {
      unmatched.push_back(static_cast<int64_t>(q));
      continue;
    }
    const Box pred = CxcywhToBox(boxes[q]);
    const Box gt = CxcywhToBox(targets.boxes[match[q]]);
    if (IoU(pred, gt) < c.track_min_iou) continue;
    if (u(rng_) < c.track_drop_prob) continue;  // augmentation: drop a true track
    result.rows.push_back(static_cast<int64_t>(q));
    result.ids.push_back(targets.ids[match[q]]);
  }
  // augmentation: false tracks, drawn after every unmatched query is known
  const int true_tracks = static_cast<int>(result.rows.size());
  for (int64_t q : SampleFalseTracks(true_tracks, std::move(unmatched), c.track_false_prob, rng_)) {
    result.rows.push_back(q);
    result.ids.push_back(-1);
  }
  if (result.rows.empty()) {
    result.boxes = torch::zeros({0, 4}, boxes.options());
  } else {
    const auto rows = torch::tensor(result.rows).to(boxes.device());
    // the reference boxes inference would feed back (jittered: a lagging or drifted track's),
    // clipped to the image
    result.boxes = ClipTrackReferenceBoxes(
        JitterTrackReferenceBoxes(boxes.index_select(0, rows), c.track_box_jitter, rng_),
        config_.model.input_width, config_.model.input_height);
  }
  return result;
}

LossParts Trainer::PairLoss(const TrainingPair& pair, StepLoss* stats) {
  const ModelConfig& m = config_.model;
  const TrainConfig& c = config_.train;
  const CosineSchedule& schedule = net_->Schedule();
  std::uniform_int_distribution<int> uniform_step(0, schedule.Steps() - 1);
  std::uniform_int_distribution<int> noisy_step(schedule.Steps() * 4 / 5, schedule.Steps() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto draw_step = [&]() {  // no extra draw at fraction 0: uniform runs keep their RNG stream
    const bool noisy = c.high_noise_fraction > 0.0 && u(rng_) < c.high_noise_fraction;
    return noisy ? noisy_step(rng_) : uniform_step(rng_);
  };
  // noised box queries of one frame: pad GT (eq. 7), diffuse in box-signal space (eq. 8)
  auto noised = [&](const FrameTargets& targets, int s) {
    torch::Tensor boxes = targets.boxes;
    const int room = m.num_boxes - static_cast<int>(boxes.size(0));
    if (c.hard_negatives > 0 && room > 0) {  // hard negatives take padding slots, never GT's
      boxes = torch::cat(
          {boxes.to(torch::kCPU).to(torch::kFloat),
           HardNegativeBoxes(boxes, std::min(c.hard_negatives, room), kHardNegativeMaxIou, rng_)});
    }
    auto x0 = BoxesToSignal(PadBoxes(boxes, m.num_boxes, rng_), m.signal_scale);
    auto xs = schedule.QSample(x0, s, SeededNormal(rng_, {m.num_boxes, 4}));
    return SignalToBoxes(xs, m.signal_scale).unsqueeze(0).to(device_);
  };
  auto time = [&](int s) {
    return torch::full({1}, static_cast<float>(s), torch::TensorOptions().device(device_));
  };

  // T-1: one reverse step without gradients (eq. 9); matched outputs become track queries
  std::vector<int64_t> track_rows;
  std::vector<int> track_ids;
  torch::Tensor prev_embeddings, prev_boxes;
  {
    torch::NoGradGuard no_grad;
    const int s = draw_step();
    Memory memory = net_->Encode(pair.previous.image.to(device_));
    DecoderOutput out =
        net_->Decode(memory, noised(pair.previous.targets, s), net_->NoTracks(device_), time(s));
    CheckFinite(out);
    auto logits = out.logits.back()[0], boxes = out.boxes.back()[0];
    const std::vector<int> match =
        MatchQueries(logits, boxes, pair.previous.targets, {}, m.num_boxes, c);
    TrainingTrackQueries selected = SelectTrackQueries(boxes, match, pair.previous.targets);
    track_rows = std::move(selected.rows);
    track_ids = std::move(selected.ids);
    if (!track_rows.empty()) {
      auto rows = torch::tensor(track_rows).to(device_);
      prev_embeddings = out.embeddings[0].index_select(0, rows).unsqueeze(0);
      prev_boxes = selected.boxes.unsqueeze(0).to(device_);
    }
  }
  stats->track_queries += static_cast<int>(track_rows.size());

  // T: decoder on [Z_T^S ; Z_{T-1}^{s0}] (eq. 10), set prediction loss
  TrackQueries tracks = net_->NoTracks(device_);
  if (!track_rows.empty()) {
    tracks.embeddings = prev_embeddings;
    tracks.boxes = prev_boxes;
  }
  const int s = draw_step();
  Memory memory = net_->Encode(pair.current.image.to(device_));
  DecoderOutput out = net_->Decode(memory, noised(pair.current.targets, s), tracks, time(s));
  CheckFinite(out);
  FrameTargets targets{pair.current.targets.boxes.to(device_), pair.current.targets.ids};
  LossParts total;
  const size_t first = c.aux_loss ? 0 : out.logits.size() - 1;
  for (size_t l = first; l < out.logits.size(); ++l) {
    auto logits = out.logits[l][0], boxes = out.boxes[l][0];
    const std::vector<int> match = AddExtraPositives(
        boxes, targets, MatchQueries(logits, boxes, targets, track_ids, m.num_boxes, c),
        m.num_boxes, c);
    LossParts part = SetPredictionLoss(logits, boxes, targets, match, c);
    total.total = total.total.defined() ? total.total + part.total : part.total;
    if (l + 1 == out.logits.size()) {
      total.classification = part.classification;
      total.l1 = part.l1;
      total.giou = part.giou;
    }
  }
  if (heatmap_) {  // dense auxiliary supervision of the finest level (training only)
    const torch::Tensor map = FinestLevelMap(memory);
    const torch::Tensor target =
        CentreHeatmapTarget(pair.current.targets.boxes, map.size(2), map.size(3));
    const torch::Tensor loss = CentreFocalLoss(heatmap_(map)[0][0], target.to(device_));
    stats->heatmap += loss.item<double>();
    total.total = total.total + c.heatmap_weight * loss;
  }
  return total;
}

StepLoss Trainer::Step(const std::vector<TrainingPair>& pairs) {
  LDT_CHECK(!pairs.empty(), "empty batch");
  net_->train();
  optimizer_->zero_grad();
  StepLoss result;
  for (const TrainingPair& pair : pairs) {
    LossParts loss = PairLoss(pair, &result);
    const double value = loss.total.item<double>();
    if (!std::isfinite(value)) {
      throw TrainingDiverged("loss is " + std::to_string(value) +
                             " (not finite); stopping, the last good checkpoint is kept");
    }
    (loss.total / static_cast<double>(pairs.size())).backward();
    result.total += value / pairs.size();
    result.classification += loss.classification / pairs.size();
    result.l1 += loss.l1 / pairs.size();
    result.giou += loss.giou / pairs.size();
  }
  result.heatmap /= static_cast<double>(pairs.size());
  std::vector<torch::Tensor> parameters = net_->parameters();
  if (heatmap_) {
    for (const torch::Tensor& p : heatmap_->parameters()) parameters.push_back(p);
  }
  const double norm = torch::nn::utils::clip_grad_norm_(parameters, config_.train.grad_clip);
  if (!std::isfinite(norm)) {
    throw TrainingDiverged("gradient norm is " + std::to_string(norm) +
                           " (not finite); stopping, the last good checkpoint is kept");
  }
  optimizer_->step();
  return result;
}

void Trainer::SetLearningRatesForStep(int64_t step) {
  const TrainConfig& c = config_.train;
  const double scale = (c.lr_drop_step > 0 && step > c.lr_drop_step) ? c.lr_drop_factor : 1.0;
  auto& groups = optimizer_->param_groups();
  LDT_CHECK(groups.size() == 2,
            "optimiser has " + std::to_string(groups.size()) + " groups, expected 2");
  static_cast<torch::optim::AdamWOptions&>(groups[0].options()).lr(c.lr_backbone * scale);
  static_cast<torch::optim::AdamWOptions&>(groups[1].options()).lr(c.lr * scale);
}

std::pair<double, double> Trainer::LearningRates() const {
  const auto& groups = optimizer_->param_groups();
  return {static_cast<const torch::optim::AdamWOptions&>(groups[0].options()).lr(),
          static_cast<const torch::optim::AdamWOptions&>(groups[1].options()).lr()};
}

void Trainer::SaveCheckpoint(const fs::path& path, int64_t step) const {
  torch::serialize::OutputArchive archive, model, optimizer;
  net_->save(model);
  optimizer_->save(optimizer);
  archive.write("model", model);
  archive.write("optimizer", optimizer);
  archive.write("step", torch::tensor(step, torch::kInt64));
  std::ostringstream rng_state;
  rng_state << rng_;
  archive.write("rng", StringToTensor(rng_state.str()));
  archive.write("config", StringToTensor(ToJson(config_).dump()));
  if (heatmap_) {
    torch::serialize::OutputArchive head;
    heatmap_->save(head);
    archive.write("heatmap_head", head);
  }
  std::ostringstream os;
  archive.save_to(os);
  WriteFileAtomic(path, os.str());
}

int64_t Trainer::LoadCheckpoint(const fs::path& path) {
  const std::string bytes = ReadFile(path);
  if (bytes.empty())
    throw InputError(path.string() + ": an empty file (0 bytes), not a checkpoint");
  torch::serialize::InputArchive archive, model, optimizer;
  try {
    std::istringstream is(bytes);
    archive.load_from(is, device_);
    torch::Tensor config_bytes;
    archive.read("config", config_bytes);
    const LdTrackConfig stored =
        ConfigFromJson(nlohmann::json::parse(TensorToString(config_bytes)));
    // inference_boxes is an inference setting (RunTraining keeps a tuned MODEL.json's)
    const std::vector<std::string> model_differences =
        ModelConfigDifferences(stored.model, config_.model, {"inference_boxes"});
    if (stored.model.profile != config_.model.profile) {
      throw InputError(path.string() + ": checkpoint was written for profile '" +
                       stored.model.profile + "', not '" + config_.model.profile + "'");
    }
    if (!model_differences.empty()) {
      throw InputError(path.string() + ": checkpoint was written with another model config " +
                       "(checkpoint -> now): " + Join(model_differences, "; ") +
                       "; to change the model, start a new run with --init-from the weights");
    }
    const std::vector<std::string> conflicts = TrainOptionConflicts(stored.train, config_.train);
    if (!conflicts.empty()) {
      throw InputError(path.string() + ": checkpoint was trained with other training options " +
                       "(checkpoint -> now): " + Join(conflicts, "; ") + ". Only " +
                       Join(ResumableTrainOptions(), ", ") +
                       " may change on resume; to change the others, start a new run with "
                       "--init-from the weights");
    }
    archive.read("model", model);
    net_->load(model);
    if (heatmap_) {
      torch::serialize::InputArchive head;
      archive.read("heatmap_head", head);
      heatmap_->load(head);
    }
    archive.read("optimizer", optimizer);
    optimizer_->load(optimizer);
    torch::Tensor step, rng_bytes;
    archive.read("step", step);
    archive.read("rng", rng_bytes);
    std::istringstream rng_state(TensorToString(rng_bytes));
    rng_state >> rng_;
    return step.item<int64_t>();
  } catch (const c10::Error& e) {
    throw InputError(path.string() +
                     ": not a readable LDTrack checkpoint: " + e.what_without_backtrace());
  }
}

namespace {

// A parameter name of the form PREFIX<K>.rest (e.g. "itrn.layers.2.ffn1.weight" with prefix
// "itrn.layers."): the index K and the rest from the dot on; `With(j)` names index j instead.
struct IndexedName {
  std::string prefix;
  int index = 0;
  std::string rest;
  std::string With(int j) const { return prefix + std::to_string(j) + rest; }
};

// Splits `name` when it starts with `prefix` followed by a decimal index and a dot.
std::optional<IndexedName> SplitIndexedName(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const size_t dot = name.find('.', prefix.size());
  if (dot == std::string::npos || dot == prefix.size()) return std::nullopt;
  const std::string digits = name.substr(prefix.size(), dot - prefix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return IndexedName{prefix, std::stoi(digits), name.substr(dot)};
}

// The source tensor for target tensor `name` when the source has `shift` fewer feature levels
// (levels finest first, so source level l is target level l + shift): the level-indexed tensors
// get the source's levels copied into the coarsest slots and keep their fresh values in the new
// finest ones. Returns false when `name` is not level-shaped or the shapes do not fit.
bool CopyShiftedLevels(const std::string& name, const std::map<std::string, torch::Tensor>& from,
                       int shift, const ModelConfig& target, torch::Tensor& dst) {
  auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  // sfen.input_projK.rest -> sfen.input_proj(K - shift).rest
  if (const auto proj = SplitIndexedName(name, "sfen.input_proj")) {
    if (proj->index < shift) return false;
    const auto it = from.find(proj->With(proj->index - shift));
    if (it == from.end() || !it->second.sizes().equals(dst.sizes())) return false;
    dst.copy_(it->second);
    return true;
  }
  const auto it = from.find(name);
  if (it == from.end()) return false;
  const torch::Tensor& src = it->second;
  const int levels = target.feature_levels, old_levels = levels - shift;
  if (name == "sfen.level_embed") {
    if (src.size(0) != old_levels) return false;
    dst.narrow(0, shift, old_levels).copy_(src);
    return true;
  }
  // deformable attention rows are (head, level, point[, xy]) major
  const int64_t heads = target.num_heads, points = target.num_points;
  const bool offsets = ends_with("sampling_offsets.weight") || ends_with("sampling_offsets.bias");
  const bool weights = ends_with("attention_weights.weight") || ends_with("attention_weights.bias");
  if (!offsets && !weights) return false;
  const int64_t per_point = offsets ? 2 : 1;
  const int64_t cols = dst.dim() == 2 ? dst.size(1) : 1;
  if (src.size(0) != heads * old_levels * points * per_point || src.numel() / src.size(0) != cols)
    return false;
  auto d = dst.view({heads, levels, points * per_point, cols});
  auto s = src.view({heads, old_levels, points * per_point, cols});
  d.narrow(1, shift, old_levels).copy_(s);
  if (weights && dst.dim() == 1) {
    // new levels start with a small share of each head's attention (2 below its mean logit), so
    // the copied levels keep their function while the fine level is learned
    auto mean = s.mean({1, 2, 3}, /*keepdim=*/true);
    d.narrow(1, 0, shift).copy_((mean - 2.0).expand({heads, shift, points, 1}));
  }
  return true;
}

// The source tensor name for target tensor `name` when the source has `source_layers` decoder
// layers: a decoder layer, class head or box head past the source's last one reads the last one
// (the heads refine the boxes layer by layer, so a copy continues the refinement); other names
// are unchanged.
std::string SourceDecoderName(const std::string& name, int source_layers) {
  for (const std::string prefix : {"itrn.layers.", "itrn.class_heads.", "itrn.box_heads."}) {
    if (const auto layer = SplitIndexedName(name, prefix)) {
      return layer->index < source_layers ? name : layer->With(source_layers - 1);
    }
  }
  return name;
}

}  // namespace

std::pair<int, int> Trainer::InitFrom(const fs::path& weights) {
  LoadedModel source = LoadWeights(weights, device_);
  std::map<std::string, torch::Tensor> from;
  for (const auto& item : source.net->named_parameters()) from[item.key()] = item.value();
  for (const auto& item : source.net->named_buffers()) from[item.key()] = item.value();
  const int shift = config_.model.feature_levels - source.config.model.feature_levels;
  int copied = 0, total = 0;
  torch::NoGradGuard no_grad;
  const int source_layers = source.config.model.decoder_layers;
  auto take = [&](const std::string& target_name, torch::Tensor& target) {
    ++total;
    const std::string name = SourceDecoderName(target_name, source_layers);
    const auto it = from.find(name);
    const bool same = it != from.end() && it->second.sizes().equals(target.sizes());
    if (shift > 0 && (name.rfind("sfen.input_proj", 0) == 0 || !same)) {
      if (CopyShiftedLevels(name, from, shift, config_.model, target)) ++copied;
      return;
    }
    if (!same) return;
    target.copy_(it->second);
    ++copied;
  };
  for (auto& item : net_->named_parameters()) take(item.key(), item.value());
  for (auto& item : net_->named_buffers()) take(item.key(), item.value());
  return {copied, total};
}

}  // namespace ldt::tracker::ldtrack
