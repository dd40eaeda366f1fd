#include "tracker/ldtrack/config.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>

#include "common/error.h"
#include "common/text.h"

namespace ldt::tracker::ldtrack {
namespace {

void Require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError("ldtrack config: " + field + ": " + reason);
}

// every declared field of a config section as one JSON object
template <class Section>
nlohmann::json FieldsToJson(const Section& section) {
  nlohmann::json out = nlohmann::json::object();
  auto write = [&out](const char* name, const auto* field, const Limits&, const char*) {
    out[name] = *field;
  };
  const_cast<Section&>(section).VisitFields(write);  // the writer only reads
  return out;
}

// the declared fields that `in` holds; the others keep their value (files written before a field
// existed keep its default)
template <class Section>
void FieldsFromJson(const nlohmann::json& in, Section* section) {
  auto read = [&in](const char* name, auto* field, const Limits&, const char*) {
    *field = in.value(name, *field);
  };
  section->VisitFields(read);
}

// "PREFIX.NAME: OLD -> NEW" for each field of `now` whose value differs in `stored` (both from
// FieldsToJson of one section type), skipping the names in `ignored`
std::vector<std::string> SectionDifferences(const nlohmann::json& stored, const nlohmann::json& now,
                                            const std::string& prefix,
                                            const std::vector<std::string>& ignored) {
  std::vector<std::string> out;
  for (const auto& item : now.items()) {
    if (std::find(ignored.begin(), ignored.end(), item.key()) != ignored.end()) continue;
    const nlohmann::json& old_value = stored.at(item.key());
    if (old_value != item.value()) {
      out.push_back(prefix + "." + item.key() + ": " + old_value.dump() + " -> " +
                    item.value().dump());
    }
  }
  return out;
}

}  // namespace

void LdTrackConfig::Validate() const {
  ValidateFields(model, "ldtrack config: model");
  const ModelConfig& m = model;
  Require(m.backbone_widths.size() == 4, "model.backbone_widths", "needs 4 stage widths");
  for (int w : m.backbone_widths)
    Require(w > 0 && w % 8 == 0, "model.backbone_widths",
            "each width must be a positive multiple of 8");
  Require(m.encoded_levels <= m.feature_levels, "model.encoded_levels",
          "must be 0 (all) .. feature_levels");
  Require(m.hidden_dim % 4 == 0, "model.hidden_dim", "must be a positive multiple of 4");
  Require(m.hidden_dim % m.num_heads == 0, "model.num_heads", "must divide hidden_dim");
  Require(m.sampling_steps <= m.diffusion_steps, "model.sampling_steps",
          "must be in 1..diffusion_steps");
  ValidateFields(tracking, "ldtrack config: tracking");
  ValidateFields(train, "ldtrack config: train");
  Require(train.max_frame_gap >= train.min_frame_gap, "train.min_frame_gap/max_frame_gap",
          "need 1 <= min <= max");
}

namespace {

// The visitor that finds the field called `name` of type T in a VisitFields walk.
template <class T>
struct FieldByName {
  const char* name;
  T* found = nullptr;
  template <class U>
  void operator()(const char* n, U* field, const Limits& /*limits*/, const char* /*doc*/) {
    if constexpr (std::is_same_v<U, T>) {
      if (std::strcmp(n, name) == 0) found = field;
    }
  }
};

// Calls f(override_field, other_field) for each field of `overrides` and the field of the
// same name in `other` (a TrackManagementConfig: T, or another TrackManagementOverrides:
// std::optional<T>); both walk VisitTrackManagementFields, so every field has its partner.
template <template <class> class Partner, class Other, class F>
void ZipOverrideFields(const TrackManagementOverrides& overrides, Other& other, F f) {
  auto visit = [&](const char* name, auto* field, const Limits&, const char*) {
    using T = typename std::remove_const_t<std::remove_pointer_t<decltype(field)>>::value_type;
    FieldByName<Partner<T>> partner{name};
    other.VisitFields(partner);
    LDT_CHECK(partner.found != nullptr, "track-management field " << name << " has no partner");
    f(*field, *partner.found);
  };
  const_cast<TrackManagementOverrides&>(overrides).VisitFields(visit);  // the walk only reads
}

template <class T>
using Plain = T;
template <class T>
using Optional = std::optional<T>;

}  // namespace

bool TrackManagementOverrides::Any() const {
  bool any = false;
  auto visit = [&](const char*, const auto* field, const Limits&, const char*) {
    any = any || field->has_value();
  };
  const_cast<TrackManagementOverrides&>(*this).VisitFields(visit);  // the walk only reads
  return any;
}

TrackManagementConfig TrackManagementOverrides::ApplyTo(TrackManagementConfig base) const {
  ZipOverrideFields<Plain>(*this, base, [](const auto& set, auto& value) {
    if (set) value = *set;
  });
  return base;
}

void TrackManagementOverrides::Merge(const TrackManagementOverrides& later) {
  ZipOverrideFields<Optional>(later, *this, [](const auto& theirs, auto& mine) {
    if (theirs) mine = theirs;
  });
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
  j["model"] = FieldsToJson(c.model);
  j["tracking"] = FieldsToJson(c.tracking);
  j["train"] = FieldsToJson(c.train);
  return j;
}

const std::vector<std::string>& ResumableTrainOptions() {
  static const std::vector<std::string> names{
      "steps",          "lr",        "lr_backbone",      "lr_drop_step",
      "lr_drop_factor", "log_every", "checkpoint_every", "high_noise_fraction"};
  return names;
}

std::vector<std::string> TrainOptionConflicts(const TrainConfig& stored, const TrainConfig& now) {
  return SectionDifferences(FieldsToJson(stored), FieldsToJson(now), "train",
                            ResumableTrainOptions());
}

std::vector<std::string> ModelConfigDifferences(const ModelConfig& stored, const ModelConfig& now,
                                                const std::vector<std::string>& ignored) {
  return SectionDifferences(FieldsToJson(stored), FieldsToJson(now), "model", ignored);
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
         t.at("n_reid").dump() + ", detect_nms_iou " + t.at("detect_nms_iou").dump() +
         ", adopt_iou " + t.at("adopt_iou").dump() + ", reid_iou " + t.at("reid_iou").dump();
}

LdTrackConfig ConfigFromJson(const nlohmann::json& j) {
  const std::string profile = j.at("model").value("profile", std::string("small"));
  LdTrackConfig c = LdTrackConfig::Profile(profile);
  FieldsFromJson(j.at("model"), &c.model);
  if (j.contains("tracking")) {
    // a key this binary does not know (an option of a newer build) would otherwise be ignored, and
    // the weights would track without it
    std::vector<std::string> known;
    for (const FieldDoc& d : FieldDocs(c.tracking)) known.push_back(d.name);
    for (const auto& item : j.at("tracking").items()) {
      if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
      throw InputError("tracking." + item.key() +
                       ": not a tracking option of this build (a newer build's weights?); known: " +
                       Join(known, ", "));
    }
    FieldsFromJson(j.at("tracking"), &c.tracking);
  }
  if (j.contains("train")) FieldsFromJson(j.at("train"), &c.train);
  c.Validate();
  return c;
}

}  // namespace ldt::tracker::ldtrack
