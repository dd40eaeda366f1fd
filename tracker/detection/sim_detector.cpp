#include "tracker/detection/sim_detector.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "common/error.h"

namespace ldt::tracker {
namespace {

double Logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

uint64_t MixSeed(uint64_t seed, int frame, uint64_t camera, uint64_t stream) {
  uint64_t h = SplitMix64(seed);
  h = SplitMix64(h ^ static_cast<uint64_t>(static_cast<uint32_t>(frame)));
  h = SplitMix64(h ^ camera);
  return SplitMix64(h ^ stream);
}

// Beta(a, b) from two gamma draws
double Beta(std::mt19937_64& rng, double a, double b) {
  std::gamma_distribution<double> ga(a, 1.0), gb(b, 1.0);
  const double x = ga(rng), y = gb(rng);
  return x / (x + y);
}

Box ClipToImage(const Box& b, int width, int height) {
  const double x1 = std::clamp(b.left, 0.0, static_cast<double>(width));
  const double y1 = std::clamp(b.top, 0.0, static_cast<double>(height));
  const double x2 = std::clamp(b.Right(), 0.0, static_cast<double>(width));
  const double y2 = std::clamp(b.Bottom(), 0.0, static_cast<double>(height));
  return Box::FromCorners(x1, y1, x2, y2);
}

}  // namespace

uint64_t CameraHash(const std::string& camera) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : camera) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

void SimDetectorConfig::Validate() const {
  ValidateFields(*this, "sim_detector");
  if (!(fp_min_aspect <= fp_max_aspect)) {
    throw InputError("sim_detector.fp_min_aspect: must be <= fp_max_aspect, got " +
                     FieldValueText(fp_min_aspect) + " and " + FieldValueText(fp_max_aspect));
  }
  if (!(fp_score_min < fp_score_max)) {
    throw InputError("sim_detector.fp_score_min: must be below fp_score_max, got " +
                     FieldValueText(fp_score_min) + " and " + FieldValueText(fp_score_max));
  }
}

SimDetector::SimDetector(const SimDetectorConfig& config) : config_(config) {
  config_.Validate();
}

double SimDetector::ImageQuality(const GroundTruthObject& object, double lighting) const {
  const SimDetectorConfig& c = config_;
  if (!object.HasImageMeasurement())
    return Logistic((std::clamp(lighting, 0.0, 1.0) - c.lighting_mid) / c.lighting_scale);
  const double snr = object.contrast / std::max(object.noise, c.noise_floor);
  return Logistic((object.contrast - c.contrast_mid) / c.contrast_scale) *
         Logistic((snr - c.snr_mid) / c.snr_scale);
}

double SimDetector::DetectionProbability(const GroundTruthObject& object, double lighting) const {
  const SimDetectorConfig& c = config_;
  return c.p_max * Logistic((object.visibility - c.visibility_mid) / c.visibility_scale) *
         Logistic((object.full_box.height - c.height_mid_px) / c.height_scale_px) *
         ImageQuality(object, lighting);
}

std::vector<Detection> SimDetector::Detect(const SimFrame& frame) const {
  const SimDetectorConfig& c = config_;
  const uint64_t camera = CameraHash(frame.camera);
  const double lighting = std::clamp(frame.lighting, 0.0, 1.0);
  std::vector<Detection> out;

  // true detections: miss, box regression toward the visible part, jitter, score
  for (const GroundTruthObject& object : frame.objects) {
    std::mt19937_64 rng(
        MixSeed(c.seed, frame.frame_index, camera,
                SplitMix64(static_cast<uint64_t>(static_cast<uint32_t>(object.id)))));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    const double p = DetectionProbability(object, lighting);
    if (!(uniform(rng) < p)) continue;
    Box base = object.full_box;
    if (object.visibility < c.visible_pull_start && object.visible_box.Area() > 0.0) {
      const double t =
          c.visible_pull_max * (c.visible_pull_start - object.visibility) / c.visible_pull_start;
      const Box& v = object.visible_box;
      base =
          Box::FromCorners(base.left + t * (v.left - base.left), base.top + t * (v.top - base.top),
                           base.Right() + t * (v.Right() - base.Right()),
                           base.Bottom() + t * (v.Bottom() - base.Bottom()));
    }
    const double cx = base.CenterX() + c.position_sigma * base.width * normal(rng);
    const double cy = base.CenterY() + c.position_sigma * base.height * normal(rng);
    const double w = base.width * std::max(0.5, 1.0 + c.size_sigma * normal(rng));
    const double h = base.height * std::max(0.5, 1.0 + c.size_sigma * normal(rng));
    const Box box =
        ClipToImage(Box{cx - w / 2, cy - h / 2, w, h}, frame.image_width, frame.image_height);
    const double quality = std::clamp(object.visibility, 0.0, 1.0) * ImageQuality(object, lighting);
    const double q = Beta(rng, 1.0 + c.true_score_concentration * quality, c.true_score_beta);
    if (box.width < 1.0 || box.height < 1.0) continue;
    out.push_back(Detection{box, c.true_score_min + (1.0 - c.true_score_min) * q, 1, {}});
  }

  // false positives: Poisson count of person-shaped boxes
  std::mt19937_64 rng(MixSeed(c.seed, frame.frame_index, camera, 0xf00dULL));
  std::poisson_distribution<int> count(c.false_positives_per_frame);
  const int n_fp = c.false_positives_per_frame > 0.0 ? count(rng) : 0;
  const double max_h = std::max(c.fp_min_height_px, c.fp_max_height_fraction * frame.image_height);
  for (int k = 0; k < n_fp; ++k) {
    std::uniform_real_distribution<double> height(c.fp_min_height_px, max_h);
    std::uniform_real_distribution<double> aspect(c.fp_min_aspect, c.fp_max_aspect);
    const double h = std::min(height(rng), static_cast<double>(frame.image_height));
    const double w = std::min(h * aspect(rng), static_cast<double>(frame.image_width));
    std::uniform_real_distribution<double> left(0.0, std::max(0.0, frame.image_width - w));
    std::uniform_real_distribution<double> top(0.0, std::max(0.0, frame.image_height - h));
    const Box box{left(rng), top(rng), w, h};
    const double score = c.fp_score_min + (c.fp_score_max - c.fp_score_min) * Beta(rng, 2.0, 3.0);
    out.push_back(Detection{box, score, 1, {}});
  }
  return out;
}

}  // namespace ldt::tracker
