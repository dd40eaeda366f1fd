#include "tracker/ldtrack/config.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ldt::tracker::ldtrack {
namespace {

void Require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError("ldtrack config: " + field + ": " + reason);
}

}  // namespace

void LdTrackConfig::Validate() const {
  const ModelConfig& m = model;
  Require(m.input_width >= 32 && m.input_height >= 32, "model.input_width/input_height",
          "must be at least 32 px");
  Require(m.backbone_widths.size() == 4, "model.backbone_widths", "needs 4 stage widths");
  for (int w : m.backbone_widths) Require(w > 0 && w % 8 == 0, "model.backbone_widths",
                                          "each width must be a positive multiple of 8");
  Require(m.feature_levels >= 1 && m.feature_levels <= 3, "model.feature_levels", "must be 1..3");
  Require(m.encoded_levels >= 0 && m.encoded_levels <= m.feature_levels, "model.encoded_levels",
          "must be 0 (all) .. feature_levels");
  Require(m.hidden_dim > 0 && m.hidden_dim % 4 == 0, "model.hidden_dim",
          "must be a positive multiple of 4");
  Require(m.num_heads > 0 && m.hidden_dim % m.num_heads == 0, "model.num_heads",
          "must divide hidden_dim");
  Require(m.ffn_dim > 0, "model.ffn_dim", "must be positive");
  Require(m.num_points > 0, "model.num_points", "must be positive");
  Require(m.encoder_layers >= 1 && m.decoder_layers >= 1, "model.encoder_layers/decoder_layers",
          "need at least one layer each");
  Require(m.num_boxes >= 1, "model.num_boxes", "must be positive");
  Require(m.inference_boxes >= 0, "model.inference_boxes", "must be >= 0 (0: num_boxes)");
  Require(m.diffusion_steps >= 2, "model.diffusion_steps", "must be at least 2");
  Require(m.sampling_steps >= 1 && m.sampling_steps <= m.diffusion_steps, "model.sampling_steps",
          "must be in 1..diffusion_steps");
  Require(m.signal_scale > 0.0, "model.signal_scale", "must be positive");
  ValidateFields(tracking, "ldtrack config: tracking");
  const TrainConfig& r = train;
  Require(r.steps >= 1, "train.steps", "must be positive");
  Require(r.batch >= 1, "train.batch", "must be positive");
  Require(r.lr > 0.0 && r.lr_backbone >= 0.0, "train.lr/lr_backbone", "must be positive");
  Require(r.lr_drop_step >= 0, "train.lr_drop_step", "must be >= 0 (0: never)");
  Require(r.lr_drop_factor > 0.0 && r.lr_drop_factor <= 1.0, "train.lr_drop_factor",
          "must be in (0, 1]");
  Require(r.grad_clip > 0.0, "train.grad_clip", "must be positive");
  Require(r.min_frame_gap >= 1 && r.max_frame_gap >= r.min_frame_gap,
          "train.min_frame_gap/max_frame_gap", "need 1 <= min <= max");
  Require(r.track_drop_prob >= 0.0 && r.track_drop_prob <= 1.0, "train.track_drop_prob",
          "must be in [0, 1]");
  Require(r.track_false_prob >= 0.0 && r.track_false_prob <= 1.0, "train.track_false_prob",
          "must be in [0, 1]");
  Require(r.high_noise_fraction >= 0.0 && r.high_noise_fraction <= 1.0, "train.high_noise_fraction",
          "must be in [0, 1]");
  Require(r.heatmap_weight >= 0.0 && std::isfinite(r.heatmap_weight), "train.heatmap_weight",
          "must be finite and >= 0");
  Require(r.log_every >= 1 && r.checkpoint_every >= 1, "train.log_every/checkpoint_every",
          "must be positive");
}

bool TrackManagementOverrides::Any() const {
  return sigma_cls || sigma_iou || detect_nms_iou || n_reid || sigma_birth || birth_frames;
}

TrackManagementConfig TrackManagementOverrides::ApplyTo(TrackManagementConfig base) const {
  if (sigma_cls) base.sigma_cls = *sigma_cls;
  if (sigma_iou) base.sigma_iou = *sigma_iou;
  if (detect_nms_iou) base.detect_nms_iou = *detect_nms_iou;
  if (n_reid) base.n_reid = *n_reid;
  if (sigma_birth) base.sigma_birth = *sigma_birth;
  if (birth_frames) base.birth_frames = *birth_frames;
  return base;
}

void TrackManagementOverrides::Merge(const TrackManagementOverrides& later) {
  if (later.sigma_cls) sigma_cls = later.sigma_cls;
  if (later.sigma_iou) sigma_iou = later.sigma_iou;
  if (later.detect_nms_iou) detect_nms_iou = later.detect_nms_iou;
  if (later.n_reid) n_reid = later.n_reid;
  if (later.sigma_birth) sigma_birth = later.sigma_birth;
  if (later.birth_frames) birth_frames = later.birth_frames;
}

LdTrackConfig LdTrackConfig::Profile(const std::string& name) {
  LdTrackConfig c;
  c.model.profile = name;
  if (name == "small") return c;
  if (name == "paper") {
    c.model.input_width = 640;
    c.model.input_height = 480;
    c.model.backbone_widths = {64, 128, 256, 512};
    c.model.hidden_dim = 288;
    c.model.ffn_dim = 1024;
    c.model.num_boxes = 500;
    c.model.encoder_layers = 6;
    c.model.decoder_layers = 6;
    // Sec. 3.1.1: the feature map of the last ResNet-18 block is flattened into the tokens
    c.model.feature_levels = 1;
    return c;
  }
  if (name == "tiny") {
    c.model.input_width = 64;
    c.model.input_height = 48;
    c.model.backbone_widths = {8, 16, 16, 32};
    c.model.feature_levels = 2;
    c.model.hidden_dim = 32;
    c.model.ffn_dim = 64;
    c.model.num_heads = 4;
    c.model.num_points = 2;
    c.model.encoder_layers = 1;
    c.model.decoder_layers = 2;
    c.model.num_boxes = 12;
    return c;
  }
  throw InputError("ldtrack profile '" + name + "': unknown (expected small, paper or tiny)");
}

nlohmann::json ToJson(const LdTrackConfig& c) {
  nlohmann::json j;
  const ModelConfig& m = c.model;
  j["model"] = {{"profile", m.profile},
                {"input_width", m.input_width},
                {"input_height", m.input_height},
                {"backbone_widths", m.backbone_widths},
                {"feature_levels", m.feature_levels},
                {"encoded_levels", m.encoded_levels},
                {"hidden_dim", m.hidden_dim},
                {"ffn_dim", m.ffn_dim},
                {"num_heads", m.num_heads},
                {"num_points", m.num_points},
                {"encoder_layers", m.encoder_layers},
                {"decoder_layers", m.decoder_layers},
                {"num_boxes", m.num_boxes},
                {"inference_boxes", m.inference_boxes},
                {"diffusion_steps", m.diffusion_steps},
                {"sampling_steps", m.sampling_steps},
                {"signal_scale", m.signal_scale}};
  const TrackManagementConfig& t = c.tracking;
  j["tracking"] = {{"sigma_cls", t.sigma_cls},
                   {"sigma_iou", t.sigma_iou},
                   {"n_reid", t.n_reid},
                   {"detect_nms_iou", t.detect_nms_iou},
                   {"sigma_birth", t.sigma_birth},
                   {"birth_frames", t.birth_frames}};
  const TrainConfig& r = c.train;
  j["train"] = {{"steps", r.steps},
                {"batch", r.batch},
                {"lr_backbone", r.lr_backbone},
                {"lr", r.lr},
                {"lr_drop_step", r.lr_drop_step},
                {"lr_drop_factor", r.lr_drop_factor},
                {"weight_decay", r.weight_decay},
                {"grad_clip", r.grad_clip},
                {"min_frame_gap", r.min_frame_gap},
                {"max_frame_gap", r.max_frame_gap},
                {"track_drop_prob", r.track_drop_prob},
                {"track_false_prob", r.track_false_prob},
                {"track_min_iou", r.track_min_iou},
                {"min_visibility", r.min_visibility},
                {"high_noise_fraction", r.high_noise_fraction},
                {"heatmap_weight", r.heatmap_weight},
                {"brightness_jitter", r.brightness_jitter},
                {"contrast_jitter", r.contrast_jitter},
                {"horizontal_flip", r.horizontal_flip},
                {"cost_class", r.cost_class},
                {"cost_l1", r.cost_l1},
                {"cost_giou", r.cost_giou},
                {"focal_alpha", r.focal_alpha},
                {"focal_gamma", r.focal_gamma},
                {"aux_loss", r.aux_loss},
                {"log_every", r.log_every},
                {"checkpoint_every", r.checkpoint_every},
                {"seed", r.seed}};
  return j;
}

const std::vector<std::string>& ResumableTrainOptions() {
  static const std::vector<std::string> names{"steps",        "lr",        "lr_backbone",
                                              "lr_drop_step", "lr_drop_factor", "log_every",
                                              "checkpoint_every", "high_noise_fraction"};
  return names;
}

std::vector<std::string> TrainOptionConflicts(const TrainConfig& stored, const TrainConfig& now) {
  LdTrackConfig a, b;
  a.train = stored;
  b.train = now;
  const nlohmann::json old_train = ToJson(a)["train"], new_train = ToJson(b)["train"];
  const auto& resumable = ResumableTrainOptions();
  std::vector<std::string> conflicts;
  for (const auto& item : new_train.items()) {
    if (std::find(resumable.begin(), resumable.end(), item.key()) != resumable.end()) continue;
    const nlohmann::json& old_value = old_train.at(item.key());
    if (old_value != item.value()) {
      conflicts.push_back("train." + item.key() + ": " + old_value.dump() + " -> " +
                          item.value().dump());
    }
  }
  return conflicts;
}

LdTrackConfig WithInferenceSettingsOf(LdTrackConfig to, const LdTrackConfig& from) {
  to.model.inference_boxes = from.model.inference_boxes;
  to.tracking = from.tracking;
  return to;
}

std::string InferenceSettingsSummary(const LdTrackConfig& c) {
  const nlohmann::json t = ToJson(c)["tracking"];
  return "inference_boxes " + std::to_string(c.model.inference_boxes) + ", sigma_cls " +
         t.at("sigma_cls").dump() + ", sigma_iou " + t.at("sigma_iou").dump() + ", n_reid " +
         t.at("n_reid").dump() + ", detect_nms_iou " + t.at("detect_nms_iou").dump();
}

LdTrackConfig ConfigFromJson(const nlohmann::json& j) {
  const std::string profile = j.at("model").value("profile", std::string("small"));
  LdTrackConfig c = LdTrackConfig::Profile(profile);
  const nlohmann::json& m = j.at("model");
  c.model.input_width = m.value("input_width", c.model.input_width);
  c.model.input_height = m.value("input_height", c.model.input_height);
  c.model.backbone_widths = m.value("backbone_widths", c.model.backbone_widths);
  c.model.feature_levels = m.value("feature_levels", c.model.feature_levels);
  c.model.encoded_levels = m.value("encoded_levels", c.model.encoded_levels);
  c.model.hidden_dim = m.value("hidden_dim", c.model.hidden_dim);
  c.model.ffn_dim = m.value("ffn_dim", c.model.ffn_dim);
  c.model.num_heads = m.value("num_heads", c.model.num_heads);
  c.model.num_points = m.value("num_points", c.model.num_points);
  c.model.encoder_layers = m.value("encoder_layers", c.model.encoder_layers);
  c.model.decoder_layers = m.value("decoder_layers", c.model.decoder_layers);
  c.model.num_boxes = m.value("num_boxes", c.model.num_boxes);
  c.model.inference_boxes = m.value("inference_boxes", c.model.inference_boxes);
  c.model.diffusion_steps = m.value("diffusion_steps", c.model.diffusion_steps);
  c.model.sampling_steps = m.value("sampling_steps", c.model.sampling_steps);
  c.model.signal_scale = m.value("signal_scale", c.model.signal_scale);
  if (j.contains("tracking")) {
    const nlohmann::json& t = j.at("tracking");
    c.tracking.sigma_cls = t.value("sigma_cls", c.tracking.sigma_cls);
    c.tracking.sigma_iou = t.value("sigma_iou", c.tracking.sigma_iou);
    c.tracking.n_reid = t.value("n_reid", c.tracking.n_reid);
    c.tracking.detect_nms_iou = t.value("detect_nms_iou", c.tracking.detect_nms_iou);
    c.tracking.sigma_birth = t.value("sigma_birth", c.tracking.sigma_birth);
    c.tracking.birth_frames = t.value("birth_frames", c.tracking.birth_frames);
  }
  if (j.contains("train")) {
    const nlohmann::json& r = j.at("train");
    TrainConfig& t = c.train;
    t.steps = r.value("steps", t.steps);
    t.batch = r.value("batch", t.batch);
    t.lr_backbone = r.value("lr_backbone", t.lr_backbone);
    t.lr = r.value("lr", t.lr);
    t.lr_drop_step = r.value("lr_drop_step", t.lr_drop_step);
    t.lr_drop_factor = r.value("lr_drop_factor", t.lr_drop_factor);
    t.weight_decay = r.value("weight_decay", t.weight_decay);
    t.grad_clip = r.value("grad_clip", t.grad_clip);
    t.cost_class = r.value("cost_class", t.cost_class);
    t.cost_l1 = r.value("cost_l1", t.cost_l1);
    t.cost_giou = r.value("cost_giou", t.cost_giou);
    t.focal_alpha = r.value("focal_alpha", t.focal_alpha);
    t.focal_gamma = r.value("focal_gamma", t.focal_gamma);
    t.aux_loss = r.value("aux_loss", t.aux_loss);
    t.min_frame_gap = r.value("min_frame_gap", t.min_frame_gap);
    t.max_frame_gap = r.value("max_frame_gap", t.max_frame_gap);
    t.track_drop_prob = r.value("track_drop_prob", t.track_drop_prob);
    t.track_false_prob = r.value("track_false_prob", t.track_false_prob);
    t.track_min_iou = r.value("track_min_iou", t.track_min_iou);
    t.min_visibility = r.value("min_visibility", t.min_visibility);
    t.high_noise_fraction = r.value("high_noise_fraction", t.high_noise_fraction);
    t.heatmap_weight = r.value("heatmap_weight", t.heatmap_weight);
    t.brightness_jitter = r.value("brightness_jitter", t.brightness_jitter);
    t.contrast_jitter = r.value("contrast_jitter", t.contrast_jitter);
    t.horizontal_flip = r.value("horizontal_flip", t.horizontal_flip);
    t.log_every = r.value("log_every", t.log_every);
    t.checkpoint_every = r.value("checkpoint_every", t.checkpoint_every);
    t.seed = r.value("seed", t.seed);
  }
  c.Validate();
  return c;
}

}  // namespace ldt::tracker::ldtrack
