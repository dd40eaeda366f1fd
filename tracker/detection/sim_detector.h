#pragma once
// SimDetector: detections made from the simulator's ground truth through a seeded error model that
// imitates a class-level person detector (a YOLOX / Faster R-CNN trained on MOT17, as the public
// detections of MOT17 and ByteTrack's inputs) rather than a perfect oracle:
//  - misses: p(detect) = p_max * S((vis - vis_mid) / vis_scale) * S((h - height_mid) / height_scale)
//            * S((light - lighting_mid) / lighting_scale), S the logistic function. Defaults give
//            0.98 for fully visible, tall (>= 80 px), well lit people (MOT17 detectors reach a recall
//            near 0.95-0.98 on unoccluded pedestrians), fall steeply below visibility 0.3, height
//            40 px and lighting 0.3 (small, mostly hidden and dark people are the usual misses);
//  - localisation: the regressed box is drawn toward the visible box as occlusion grows (real
//            detectors box the visible part), then jittered with sigma 0.03 w, 0.03 h on the
//            centre and 5 % on width and height;
//  - false positives: Poisson(0.3) per frame, person-shaped boxes anywhere in the image (the
//            background clutter of a detector thresholded near 0.1);
//  - scores: true detections 0.3 + 0.7 Beta(1 + 7 q, 3), q = visibility x lighting quality (mean
//            about 0.81 when fully visible and lit, often below 0.5 when occluded, so ByteTrack's
//            low-score stage has work to do); false positives 0.1 + 0.5 Beta(2, 3) in [0.1, 0.6].
// Deterministic: each object's draws come from a generator seeded by (seed, frame, camera, id),
// false positives from (seed, frame, camera), so results do not depend on call order.
#include <cstdint>
#include <string>
#include <vector>

#include "tracker/core/types.h"

namespace ldt::tracker {

/// One person of the ground truth as a camera sees it (no simulator types).
struct GroundTruthObject {
  int id = 0;               // ground-truth identity
  Box full_box;             // amodal box (px), clipped to the image
  Box visible_box;          // box of the visible pixels (px); may be empty when hidden
  double visibility = 1.0;  // visible fraction of the full box in [0, 1]
  double distance_m = 0.0;  // camera-to-person distance (m); informational
};

/// One camera frame of ground truth.
struct SimFrame {
  std::vector<GroundTruthObject> objects;
  double lighting = 1.0;    // scene brightness in [0, 1] (1 = well lit, 0 = dark)
  int frame_index = 0;      // 0-based
  std::string camera;       // camera name; part of the seed
  int image_width = 640;    // px
  int image_height = 480;   // px
};

struct SimDetectorConfig {
  uint64_t seed = 1;
  double p_max = 0.98;            // detection probability of an ideal person
  double visibility_mid = 0.2;    // logistic midpoint and scale in visibility
  double visibility_scale = 0.04;
  double height_mid_px = 25.0;    // logistic midpoint and scale in box height (px)
  double height_scale_px = 5.0;
  double lighting_mid = 0.2;      // logistic midpoint and scale in lighting
  double lighting_scale = 0.04;
  double position_sigma = 0.03;   // centre jitter, fraction of w (x) and h (y)
  double size_sigma = 0.05;       // relative jitter of w and h
  double visible_pull_start = 0.6;  // below this visibility the box moves toward the visible box
  double visible_pull_max = 0.8;    // fraction of the way at visibility 0
  double false_positives_per_frame = 0.3;  // Poisson mean
  double fp_min_height_px = 40.0;   // false positive heights uniform in [min, max_fraction * H]
  double fp_max_height_fraction = 0.6;
  double fp_min_aspect = 0.35;      // false positive w / h uniform in [min, max]
  double fp_max_aspect = 0.45;
  double true_score_min = 0.3;      // true scores in [true_score_min, 1]
  double true_score_concentration = 7.0;  // Beta(1 + c q, true_score_beta)
  double true_score_beta = 3.0;
  double fp_score_min = 0.1;        // false positive scores in [fp_score_min, fp_score_max]
  double fp_score_max = 0.6;
  /// Throws ldt::InputError naming the field if a value is out of range.
  void Validate() const;
};

class SimDetector {
 public:
  explicit SimDetector(const SimDetectorConfig& config);
  /// The detections of one frame (boxes in px, clipped to the image; class 1; no embedding).
  std::vector<Detection> Detect(const SimFrame& frame) const;
  /// The model's detection probability for one object under `lighting` in [0, 1].
  double DetectionProbability(const GroundTruthObject& object, double lighting) const;
  const SimDetectorConfig& config() const { return config_; }

 private:
  SimDetectorConfig config_;
};

/// FNV-1a 64-bit hash of a camera name (stable across platforms, used in seeds).
uint64_t CameraHash(const std::string& camera);

}  // namespace ldt::tracker
