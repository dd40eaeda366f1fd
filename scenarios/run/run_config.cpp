#include "scenarios/run/run_config.h"

#include <functional>
#include <map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "scenarios/scenario/yaml_fields.h"

namespace ldt::scenarios {
namespace {

// one section: its keys and how each one is read into the config
class SectionReader {
 public:
  void Double(const std::string& key, double* target) {
    readers_[key] = [key, target](const YamlFields& f) { *target = f.Number(key, *target); };
  }
  void Int(const std::string& key, int* target) {
    readers_[key] = [key, target](const YamlFields& f) { *target = f.Integer(key, *target); };
  }
  void OptionalDouble(const std::string& key, std::optional<double>* target) {
    readers_[key] = [key, target](const YamlFields& f) { *target = f.Number(key, 0.0); };
  }
  void OptionalInt(const std::string& key, std::optional<int>* target) {
    readers_[key] = [key, target](const YamlFields& f) { *target = f.Integer(key, 0); };
  }
  void Bool(const std::string& key, bool* target) {
    readers_[key] = [key, target](const YamlFields& f) { *target = f.Bool(key, *target); };
  }
  void String(const std::string& key, std::string* target) {
    readers_[key] = [key, target](const YamlFields& f) { *target = f.String(key, *target); };
  }
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const auto& [k, r] : readers_) keys.push_back(k);
    return keys;
  }
  void Read(const YamlFields& fields) const {
    for (const auto& [k, r] : readers_)
      if (fields.Has(k)) r(fields);
  }

 private:
  std::map<std::string, std::function<void(const YamlFields&)>> readers_;
};

// the `sort:` section: SORT
void ReadSortSection(RunConfig* c, SectionReader* r) {
  SectionReader& sort = *r;
  sort.Int("max_age", &c->trackers.sort.max_age);
  sort.Int("min_hits", &c->trackers.sort.min_hits);
  sort.Double("iou_threshold", &c->trackers.sort.iou_threshold);
  sort.Double("min_detection_score", &c->trackers.sort.min_detection_score);
}

// the `deepsort:` section: DeepSORT
void ReadDeepsortSection(RunConfig* c, SectionReader* r) {
  SectionReader& ds = *r;
  ds.Double("max_cosine_distance", &c->trackers.deepsort.max_cosine_distance);
  ds.Int("gallery_budget", &c->trackers.deepsort.gallery_budget);
  ds.Double("max_iou_distance", &c->trackers.deepsort.max_iou_distance);
  ds.Int("max_age", &c->trackers.deepsort.max_age);
  ds.Int("n_init", &c->trackers.deepsort.n_init);
  ds.Bool("gate_only_position", &c->trackers.deepsort.gate_only_position);
  ds.Double("min_detection_score", &c->trackers.deepsort.min_detection_score);
  ds.Int("max_output_time_since_update", &c->trackers.deepsort.max_output_time_since_update);
  ds.String("reid_weights", &c->trackers.deepsort.reid_weights);
  ds.Double("min_detection_height", &c->trackers.deepsort.min_detection_height);
  ds.Double("nms_max_overlap", &c->trackers.deepsort.nms_max_overlap);
}

// the `bytetrack:` section: ByteTrack
void ReadBytetrackSection(RunConfig* c, SectionReader* r) {
  SectionReader& bt = *r;
  bt.Double("track_thresh", &c->trackers.bytetrack.track_thresh);
  bt.Double("low_thresh", &c->trackers.bytetrack.low_thresh);
  bt.Double("match_thresh", &c->trackers.bytetrack.match_thresh);
  bt.Double("second_match_thresh", &c->trackers.bytetrack.second_match_thresh);
  bt.Double("unconfirmed_match_thresh", &c->trackers.bytetrack.unconfirmed_match_thresh);
  bt.Double("new_track_margin", &c->trackers.bytetrack.new_track_margin);
  bt.Int("track_buffer", &c->trackers.bytetrack.track_buffer);
  bt.Double("frame_rate", &c->trackers.bytetrack.frame_rate);
  bt.Bool("fuse_score", &c->trackers.bytetrack.fuse_score);
  bt.Double("duplicate_iou_distance", &c->trackers.bytetrack.duplicate_iou_distance);
  bt.Double("min_box_area", &c->trackers.bytetrack.min_box_area);
  bt.Double("max_aspect_ratio", &c->trackers.bytetrack.max_aspect_ratio);
  bt.Bool("pixel_inclusive_iou", &c->trackers.bytetrack.pixel_inclusive_iou);
}

// the `ldtrack:` section: LDTrack (track management overrides and the weights)
void ReadLdtrackSection(RunConfig* c, SectionReader* r) {
  SectionReader& ld = *r;
  ld.OptionalDouble("sigma_cls", &c->ldtrack.sigma_cls);
  ld.OptionalDouble("sigma_iou", &c->ldtrack.sigma_iou);
  ld.OptionalInt("n_reid", &c->ldtrack.n_reid);
  ld.OptionalDouble("detect_nms_iou", &c->ldtrack.detect_nms_iou);
  ld.OptionalDouble("sigma_birth", &c->ldtrack.sigma_birth);
  ld.OptionalInt("birth_frames", &c->ldtrack.birth_frames);
  ld.String("weights", &c->trackers.ldtrack_weights);  // tracker and detector; empty: committed
}

// the `sim_detector:` section: the simulated detector
void ReadSimDetectorSection(RunConfig* c, SectionReader* r) {
  SectionReader& sd = *r;
  tracker::SimDetectorConfig& d = c->sim_detector;
  sd.Double("p_max", &d.p_max);
  sd.Double("visibility_mid", &d.visibility_mid);
  sd.Double("visibility_scale", &d.visibility_scale);
  sd.Double("height_mid_px", &d.height_mid_px);
  sd.Double("height_scale_px", &d.height_scale_px);
  sd.Double("lighting_mid", &d.lighting_mid);
  sd.Double("lighting_scale", &d.lighting_scale);
  sd.Double("contrast_mid", &d.contrast_mid);
  sd.Double("contrast_scale", &d.contrast_scale);
  sd.Double("snr_mid", &d.snr_mid);
  sd.Double("snr_scale", &d.snr_scale);
  sd.Double("noise_floor", &d.noise_floor);
  sd.Double("position_sigma", &d.position_sigma);
  sd.Double("size_sigma", &d.size_sigma);
  sd.Double("visible_pull_start", &d.visible_pull_start);
  sd.Double("visible_pull_max", &d.visible_pull_max);
  sd.Double("false_positives_per_frame", &d.false_positives_per_frame);
  sd.Double("fp_min_height_px", &d.fp_min_height_px);
  sd.Double("fp_max_height_fraction", &d.fp_max_height_fraction);
  sd.Double("fp_min_aspect", &d.fp_min_aspect);
  sd.Double("fp_max_aspect", &d.fp_max_aspect);
  sd.Double("true_score_min", &d.true_score_min);
  sd.Double("true_score_concentration", &d.true_score_concentration);
  sd.Double("true_score_beta", &d.true_score_beta);
  sd.Double("fp_score_min", &d.fp_score_min);
  sd.Double("fp_score_max", &d.fp_score_max);
}

// the `hog:` section: the HOG detector
void ReadHogSection(RunConfig* c, SectionReader* r) {
  SectionReader& hog = *r;
  hog.Double("hit_threshold", &c->hog.hit_threshold);
  hog.Double("scale", &c->hog.scale);
  hog.Int("win_stride_px", &c->hog.win_stride_px);
  hog.Int("padding_px", &c->hog.padding_px);
  hog.Double("group_threshold", &c->hog.group_threshold);
  hog.Double("upscale", &c->hog.upscale);
  hog.Double("score_slope", &c->hog.score_slope);
  hog.Double("score_offset", &c->hog.score_offset);
  hog.Bool("correct_window_margin", &c->hog.correct_window_margin);
  hog.Double("margin_left_fraction", &c->hog.margin_left_fraction);
  hog.Double("margin_top_fraction", &c->hog.margin_top_fraction);
  hog.Double("kept_width_fraction", &c->hog.kept_width_fraction);
  hog.Double("kept_height_fraction", &c->hog.kept_height_fraction);
}

std::map<std::string, SectionReader> Sections(RunConfig* c) {
  std::map<std::string, SectionReader> s;
  ReadSortSection(c, &s["sort"]);
  ReadDeepsortSection(c, &s["deepsort"]);
  ReadBytetrackSection(c, &s["bytetrack"]);
  ReadLdtrackSection(c, &s["ldtrack"]);
  ReadSimDetectorSection(c, &s["sim_detector"]);
  ReadHogSection(c, &s["hog"]);
  return s;
}

// a Validate() error carries the field name; prefix the file so the user knows where to look
template <typename Config>
void ValidateIn(const Config& config, const std::string& file) {
  try {
    config.Validate();
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
}

}  // namespace

void RunConfig::Validate() const {
  trackers.sort.Validate();
  trackers.deepsort.Validate();
  trackers.bytetrack.Validate();
  sim_detector.Validate();
  hog.Validate();
  const auto& ld = ldtrack;
  if (ld.sigma_cls && !(*ld.sigma_cls > 0.0 && *ld.sigma_cls < 1.0))
    throw InputError("ldtrack.sigma_cls must be in (0, 1)");
  if (ld.sigma_iou && !(*ld.sigma_iou > 0.0 && *ld.sigma_iou <= 1.0))
    throw InputError("ldtrack.sigma_iou must be in (0, 1]");
  if (ld.n_reid && *ld.n_reid < 0) throw InputError("ldtrack.n_reid must be >= 0");
  if (ld.detect_nms_iou && !(*ld.detect_nms_iou > 0.0 && *ld.detect_nms_iou <= 1.0))
    throw InputError("ldtrack.detect_nms_iou must be in (0, 1]");
}

std::vector<std::string> RunConfigSections() {
  return {"sort", "deepsort", "bytetrack", "ldtrack", "sim_detector", "hog"};
}

RunConfig ParseRunConfig(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML (" + e.msg + ")");
  }
  RunConfig config;
  if (!root || root.IsNull()) return config;  // an empty file keeps every default
  const YamlFields top(root, file, "", RunConfigSections());
  const std::map<std::string, SectionReader> sections = Sections(&config);
  for (const std::string& name : RunConfigSections()) {
    if (!top.Has(name)) continue;
    const SectionReader& reader = sections.at(name);
    reader.Read(top.Child(name, reader.Keys()));
  }
  ValidateIn(config, file);
  return config;
}

RunConfig LoadRunConfig(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": run config file not found");
  return ParseRunConfig(ReadFile(path), path.string());
}

}  // namespace ldt::scenarios
