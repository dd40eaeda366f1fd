#include "tracker/ldtrack/config.h"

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
  const TrackManagementConfig& t = tracking;
  Require(t.sigma_cls > 0.0 && t.sigma_cls < 1.0, "tracking.sigma_cls", "must be in (0, 1)");
  Require(t.sigma_iou > 0.0 && t.sigma_iou <= 1.0, "tracking.sigma_iou", "must be in (0, 1]");
  Require(t.n_reid >= 0, "tracking.n_reid", "must be >= 0");
  Require(t.detect_nms_iou > 0.0 && t.detect_nms_iou <= 1.0, "tracking.detect_nms_iou",
          "must be in (0, 1]");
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
  Require(r.log_every >= 1 && r.checkpoint_every >= 1, "train.log_every/checkpoint_every",
          "must be positive");
}

bool TrackManagementOverrides::Any() const {
  return sigma_cls || sigma_iou || detect_nms_iou || n_reid;
}

TrackManagementConfig TrackManagementOverrides::ApplyTo(TrackManagementConfig base) const {
  if (sigma_cls) base.sigma_cls = *sigma_cls;
  if (sigma_iou) base.sigma_iou = *sigma_iou;
  if (detect_nms_iou) base.detect_nms_iou = *detect_nms_iou;
  if (n_reid) base.n_reid = *n_reid;
  return base;
}

void TrackManagementOverrides::Merge(const TrackManagementOverrides& later) {
  if (later.sigma_cls) sigma_cls = later.sigma_cls;
  if (later.sigma_iou) sigma_iou = later.sigma_iou;
  if (later.detect_nms_iou) detect_nms_iou = later.detect_nms_iou;
  if (later.n_reid) n_reid = later.n_reid;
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
                   {"detect_nms_iou", t.detect_nms_iou}};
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
                {"brightness_jitter", r.brightness_jitter},
                {"seed", r.seed}};
  return j;
}

LdTrackConfig ConfigFromJson(const nlohmann::json& j) {
  const std::string profile = j.at("model").value("profile", std::string("small"));
  LdTrackConfig c = LdTrackConfig::Profile(profile);
  const nlohmann::json& m = j.at("model");
  c.model.input_width = m.value("input_width", c.model.input_width);
  c.model.input_height = m.value("input_height", c.model.input_height);
  c.model.backbone_widths = m.value("backbone_widths", c.model.backbone_widths);
  c.model.feature_levels = m.value("feature_levels", c.model.feature_levels);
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
  }
  c.Validate();
  return c;
}

}  // namespace ldt::tracker::ldtrack
