#pragma once
// SimDetector: detections made from the simulator's ground truth through a seeded error model that
// imitates a class-level person detector (a YOLOX / Faster R-CNN trained on MOT17, as the public
// detections of MOT17 and ByteTrack's inputs) rather than a perfect oracle:
//  - misses: p(detect) = p_max * S((vis - vis_mid) / vis_scale) * S((h - height_mid) /
//  height_scale)
//            * I, S the logistic function and I the image term: what the final camera image shows
//            of the person (after exposure, gain noise, motion blur and JPEG; measured by the
//            simulator over the person's segmented pixels, see
//            sim/ground_truth/image_appearance.h):
//              I = S((C - contrast_mid) / contrast_scale) * S((C / max(N, noise_floor) - snr_mid) /
//              snr_scale)
//            with C the person's RMS contrast against the surrounding background and N the image
//            noise sigma (grey levels). The scene's nominal light level plays no part: a dark scene
//            that the auto-exposure brightens is detected like a lit one, a scene left dark (low
//            contrast in grey levels) or a person drowned in noise is missed. Without a measurement
//            (contrast < 0: a dataset written before these columns) I falls back to the old frame
//            lighting term S((light - lighting_mid) / lighting_scale). Defaults give 0.98 for fully
//            visible, tall (>= 80 px), well lit people (MOT17 detectors reach a recall near
//            0.95-0.98 on unoccluded pedestrians), fall steeply below visibility 0.3, height 40 px,
//            contrast 7 grey levels and contrast-to-noise 1.5 (small, mostly hidden, dark and
//            noise-drowned people are the usual misses). Measured in an office: lit people show
//            a contrast of 29-53 (5th-75th percentile) at noise 0.7; under the `dark` preset with
//            auto-exposure (gain 8) 18-58 at noise 6.7, so they stay found; with auto-exposure off
//            2-4 where they stand against dark walls, so they are lost;
//  - localisation: the regressed box is drawn toward the visible box as occlusion grows (real
//            detectors box the visible part), then jittered with sigma 0.03 w, 0.03 h on the
//            centre and 5 % on width and height;
//  - false positives: Poisson(0.3) per frame, person-shaped boxes anywhere in the image (the
//            background clutter of a detector thresholded near 0.1);
//  - scores: true detections 0.3 + 0.7 Beta(1 + 7 q, 3), q = visibility x image term I (mean
//            about 0.81 when fully visible and lit, often below 0.5 when occluded, so ByteTrack's
//            low-score stage has work to do); false positives 0.1 + 0.5 Beta(2, 3) in [0.1, 0.6].
// Deterministic: each object's draws come from a generator seeded by (seed, frame, camera, id),
// false positives from (seed, frame, camera), so results do not depend on call order.
#include <cstdint>
#include <string>
#include <vector>

#include "common/config_fields.h"
#include "tracker/core/types.h"

namespace ldt::tracker {

/// One person of the ground truth as a camera sees it (no simulator types).
struct GroundTruthObject {
  int id = 0;               // ground-truth identity
  Box full_box;             // amodal box (px), clipped to the image
  Box visible_box;          // box of the visible pixels (px); may be empty when hidden
  double visibility = 1.0;  // visible fraction of the full box in [0, 1]
  double distance_m = 0.0;  // camera-to-person distance (m); informational
  // What the final image shows of the person, 8-bit grey levels (gt/extra.csv columns luminance,
  // background_luminance, contrast, noise). contrast < 0: not measured (the detector then uses
  // the frame's lighting level); all 0 for a person without visible pixels.
  double luminance = -1.0;             // mean luma of the person's visible pixels
  double background_luminance = -1.0;  // mean luma of the ring around the visible box
  double contrast = -1.0;              // noise-corrected RMS contrast against the background
  double noise = -1.0;                 // image noise sigma around the person
  bool HasImageMeasurement() const { return contrast >= 0.0; }
};

/// One camera frame of ground truth.
struct SimFrame {
  std::vector<GroundTruthObject> objects;
  double lighting = 1.0;   // nominal scene brightness in [0, 1] (1 = well lit, 0 = dark); used
                           // only for objects without an image measurement
  int frame_index = 0;     // 0-based
  std::string camera;      // camera name; part of the seed
  int image_width = 640;   // px
  int image_height = 480;  // px
};

struct SimDetectorConfig {
  uint64_t seed = 1;  // set from the scenario seed (not a run-config field)
  double p_max = 0.98;
  double visibility_mid = 0.2;
  double visibility_scale = 0.04;
  double height_mid_px = 25.0;
  double height_scale_px = 5.0;
  double lighting_mid = 0.2;
  double lighting_scale = 0.04;
  double contrast_mid = 7.0;
  double contrast_scale = 1.0;
  double snr_mid = 1.5;
  double snr_scale = 0.3;
  double noise_floor = 0.5;
  double position_sigma = 0.03;
  double size_sigma = 0.05;
  double visible_pull_start = 0.6;
  double visible_pull_max = 0.8;
  double false_positives_per_frame = 0.3;
  double fp_min_height_px = 40.0;
  double fp_max_height_fraction = 0.6;
  double fp_min_aspect = 0.35;
  double fp_max_aspect = 0.45;
  double true_score_min = 0.3;
  double true_score_concentration = 7.0;
  double true_score_beta = 3.0;
  double fp_score_min = 0.1;
  double fp_score_max = 0.6;

  /// The fields except seed, their ranges and meaning (common/config_fields.h).
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("p_max", &p_max, Closed(0, 1), "detection probability of an ideal person");
    v("visibility_mid", &visibility_mid, AnyValue(), "logistic midpoint in visibility");
    v("visibility_scale", &visibility_scale, Above(0), "logistic scale in visibility");
    v("height_mid_px", &height_mid_px, AnyValue(), "logistic midpoint in box height (px)");
    v("height_scale_px", &height_scale_px, Above(0), "logistic scale in box height (px)");
    v("lighting_mid", &lighting_mid, AnyValue(),
      "logistic midpoint in frame lighting (the fallback for objects without an image "
      "measurement)");
    v("lighting_scale", &lighting_scale, Above(0), "logistic scale in frame lighting");
    v("contrast_mid", &contrast_mid, AtLeast(0),
      "logistic midpoint in the person's image contrast (grey levels, 0-255)");
    v("contrast_scale", &contrast_scale, Above(0),
      "logistic scale in image contrast (grey levels)");
    v("snr_mid", &snr_mid, AtLeast(0), "logistic midpoint in contrast / noise sigma");
    v("snr_scale", &snr_scale, Above(0), "logistic scale in contrast / noise sigma");
    v("noise_floor", &noise_floor, Above(0),
      "grey levels: noise below this counts as this much (8-bit quantisation), so a clean render "
      "does not divide by zero");
    v("position_sigma", &position_sigma, AtLeast(0), "centre jitter, fraction of w (x) and h (y)");
    v("size_sigma", &size_sigma, ClosedOpen(0, 0.5), "relative jitter of w and h");
    v("visible_pull_start", &visible_pull_start, OpenClosed(0, 1),
      "below this visibility the box moves toward the visible box");
    v("visible_pull_max", &visible_pull_max, Closed(0, 1), "fraction of the way at visibility 0");
    v("false_positives_per_frame", &false_positives_per_frame, AtLeast(0), "Poisson mean");
    v("fp_min_height_px", &fp_min_height_px, Above(0),
      "false positive heights uniform in [fp_min_height_px, fp_max_height_fraction * H]");
    v("fp_max_height_fraction", &fp_max_height_fraction, OpenClosed(0, 1), "see fp_min_height_px");
    v("fp_min_aspect", &fp_min_aspect, Above(0),
      "false positive w / h uniform in [fp_min_aspect, fp_max_aspect] (min <= max)");
    v("fp_max_aspect", &fp_max_aspect, Above(0), "see fp_min_aspect");
    v("true_score_min", &true_score_min, ClosedOpen(0, 1), "true scores in [true_score_min, 1]");
    v("true_score_concentration", &true_score_concentration, AtLeast(0),
      "true scores: Beta(1 + c q, true_score_beta)");
    v("true_score_beta", &true_score_beta, Above(0), "see true_score_concentration");
    v("fp_score_min", &fp_score_min, ClosedOpen(0, 1),
      "false positive scores in [fp_score_min, fp_score_max] (min < max)");
    v("fp_score_max", &fp_score_max, OpenClosed(0, 1), "see fp_score_min");
  }
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

class SimDetector {
 public:
  explicit SimDetector(const SimDetectorConfig& config);
  /// The detections of one frame (boxes in px, clipped to the image; class 1; no embedding).
  std::vector<Detection> Detect(const SimFrame& frame) const;
  /// The model's detection probability for one object; `lighting` in [0, 1] (the frame's level)
  /// matters only when the object has no image measurement.
  double DetectionProbability(const GroundTruthObject& object, double lighting) const;
  /// The image term I in [0, 1] of the model (see above).
  double ImageQuality(const GroundTruthObject& object, double lighting) const;
  const SimDetectorConfig& config() const { return config_; }

 private:
  SimDetectorConfig config_;
};

/// FNV-1a 64-bit hash of a camera name (stable across platforms, used in seeds).
uint64_t CameraHash(const std::string& camera);

}  // namespace ldt::tracker
