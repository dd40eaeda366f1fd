#pragma once
// Camera-motion compensation (as BoT-SORT's global motion compensation, with a homography in place
// of its affine map): the image motion from one frame to the next, estimated from sparse features
// of the background, so that a tracker can move its tracks' boxes with the camera before it looks
// for them. A turning robot moves every person in its side cameras by tens of px per frame (a
// 90-degree camera turning 0.08 rad per frame moves the image centre 25 px at 640 px width), far
// more than the people move themselves.
//
// Method: Shi-Tomasi corners of the previous frame (greyscale, downscaled to at most
// CameraMotionOptions::width px wide), outside the masked boxes (the tracked people, whose own
// motion is not the camera's: a near person walking past covers much of the frame and would
// outvote the background); tracked into the current frame by pyramidal Lucas-Kanade flow and
// back (a corner on a straight edge or in flat noise slides along it and does not return, so it
// is dropped); a homography fitted to the rest with RANSAC, which leaves out the remaining corners
// on moving people as outliers. Pure camera rotation moves the image by exactly a homography, for
// any depth; translation gives parallax, which RANSAC resolves to the dominant surface. When too
// few corners match or the fit is implausible, the estimate is the identity. About 1 ms per
// 640x480 frame on one core (MODEL_CARD.md, "eighteenth session").
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/core/box.h"

namespace ldt::tracker {

/// A homography of image px (x right, y down, origin at the top-left corner) from the previous
/// frame to the current one: (x', y', w') = H (x, y, 1), row-major.
struct ImageMotion {
  std::array<double, 9> h{1, 0, 0, 0, 1, 0, 0, 0, 1};

  /// True for the identity map (no motion, or no estimate).
  bool IsIdentity() const;
  /// Where point (x, y) of the previous frame lies in the current one, px.
  void MapPoint(double x, double y, double* out_x, double* out_y) const;
  /// How far the map moves the centre of a `width` x `height` px image, px.
  double CentreShift(int width, int height) const;
  /// `box` (previous-frame px) in the current frame: each side is the mean of its two mapped
  /// corners' coordinate (a box stays axis-aligned and keeps its centre's motion).
  Box Apply(const Box& box) const;
  /// The map a share `share` (0..1) of the way from the identity to this one: each entry of H
  /// (normalised so that h[8] = 1) blended linearly, which for the small per-frame motions of a
  /// camera scales its shift, rotation and zoom alike (0: the identity, 1: this map).
  ImageMotion Blend(double share) const;
};

/// Settings of the estimator (the defaults were measured on the simulator's 640x480 frames).
struct CameraMotionOptions {
  int width = 160;              // px: frames are downscaled to at most this width first
  int max_corners = 300;        // Shi-Tomasi corners taken from the previous frame
  double min_distance = 6.0;    // px (downscaled) between two corners
  double max_round_trip = 0.5;  // px (downscaled): a corner tracked back must land this near
  int min_matches = 12;         // fewer tracked corners or RANSAC inliers: identity
  double ransac_px = 1.5;       // RANSAC reprojection threshold, px (downscaled)
  double max_shift = 0.25;      // image-centre displacement above this share of the width: identity
  double max_scale = 0.2;       // |scale - 1| above this (|det| of the linear part): identity
};

/// A frame as the estimator reads it: grey, at most CameraMotionOptions::width px wide.
struct MotionFrame {
  cv::Mat grey;                           // 8-bit, one channel
  double scale = 1.0;                     // frame px per px of `grey`
  int frame_width = 0, frame_height = 0;  // px of the frame it came from
};

/// Estimates the camera's image motion between consecutive frames of one camera.
class CameraMotionEstimator {
 public:
  explicit CameraMotionEstimator(const CameraMotionOptions& options = {});
  /// `bgr` (an 8-bit BGR or grey image) as Next reads it (so a tuning run can keep it small).
  MotionFrame Prepare(const cv::Mat& bgr) const;
  /// The motion from the previous frame given to this one (the identity for the first frame after
  /// construction or Reset, when the frame size changed, or when the estimate fails).
  /// `mask_boxes` (px of the previous frame) are left out of the feature search.
  ImageMotion Next(const MotionFrame& frame, const std::vector<Box>& mask_boxes = {});
  /// Forgets the previous frame.
  void Reset();

 private:
  CameraMotionOptions options_;
  MotionFrame previous_;  // grey.empty() before the first frame
};

}  // namespace ldt::tracker
