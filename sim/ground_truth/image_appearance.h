#pragma once
// What the final camera image shows of one person: measured on the image the sensor delivers
// (after motion blur, exposure gain, gain noise and JPEG, i.e. the pixels written as the frame's
// JPEG) over the person's visible pixels taken from the segmentation render. The SimDetector's
// image term reads these instead of the scene's nominal light level, so a dark scene that the
// auto-exposure brightens is seen as bright, and one left dark (or drowned in gain noise) is not.
//
// Luminance is BT.601 luma Y = 0.299 R + 0.587 G + 0.114 B in 8-bit grey levels (0-255).
//   luminance             mean Y of the person's visible pixels
//   background_luminance  mean Y of the ring: the visible box grown by ring_fraction of its size
//                         on each side (at least min_ring_px), minus every pixel of that person
//   noise                 the image's noise sigma (grey levels), one estimate per image: on its
//                         luma at half resolution (2x2 means), the median absolute response of
//                         the 3x3 Laplacian [1 -2 1; -2 4 -2; 1 -2 1], times 2 / (0.6745 * 6)
//                         (white noise of sigma s gives 2x2 means of sigma s / 2 and a Laplacian
//                         of sigma 3 s; the median ignores the minority of pixels on edges). Half
//                         resolution because JPEG removes most of the noise's finest scale but
//                         little of the next: after JPEG 80-85 this reads within ~10 % of the
//                         luma noise's true sigma, the full-resolution Laplacian half of it. One
//                         estimate per image because the gain noise is the same everywhere and a
//                         small person's box holds more structure than flat background
//   contrast              noise-corrected RMS contrast of the person against the background
//                         mean: sqrt(max(0, mean over person pixels of (Y - background)^2
//                         - noise^2)), grey levels; it grows with the mean difference and with
//                         the person's own structure (clothes, face, shading), and shrinks when
//                         the image is dark or blurred
// A person with no visible pixels has measured = false and zeros.
#include <opencv2/core.hpp>

namespace ldt::sim {

struct ImageAppearance {
  bool measured = false;            // false: no visible pixels (or no segmentation)
  double luminance = 0;             // grey levels
  double background_luminance = 0;  // grey levels
  double contrast = 0;              // grey levels
  double noise = 0;                 // grey levels (sigma)
};

struct ImageAppearanceConfig {
  double ring_fraction = 0.25;    // ring width, fraction of the visible box's width / height
  int min_ring_px = 4;            // at least this many pixels of ring on each side
  int max_noise_samples = 16384;  // the noise median uses at most about this many pixels (strided)
};

/// The noise sigma (grey levels) of `bgr` (CV_8UC3, the final image), as described above.
double EstimateImageNoise(const cv::Mat& bgr, const ImageAppearanceConfig& config = {});

/// Measures person `id` in `bgr` (CV_8UC3, the final image) given `person_id` (CV_32S, same size:
/// per pixel the id of the person drawn there, 0 for none), the person's visible box `box` (the
/// bounding box of its pixels in `person_id`; clipped to the image here) and the image's noise
/// sigma `noise` (EstimateImageNoise).
ImageAppearance MeasureImageAppearance(const cv::Mat& bgr, const cv::Mat& person_id, int id,
                                       const cv::Rect& box, double noise,
                                       const ImageAppearanceConfig& config = {});

}  // namespace ldt::sim
